// The optimizers' options are declared as fields (objective/fields.hpp): key, meaning, range,
// parsing and printing, once.
#pragma once

#include "objective/fields.hpp"

namespace gaitopt::optimizers {

// One option of an options struct O.
template <typename O>
using OptionField = objective::Field<O>;

using objective::ApplyFields;
using objective::AutoIntField;
using objective::AutoRealField;
using objective::BoolField;
using objective::CheckedOptions;
using objective::ChoiceField;
using objective::FieldSlot;
using objective::FieldValues;
using objective::InInterval;
using objective::IntervalText;
using objective::IntField;
using objective::NotDeduced;
using objective::ParseUnsignedList;
using objective::RealField;
using objective::UnknownOption;
using objective::UnsignedListField;
using objective::ValidateFields;

}  // namespace gaitopt::optimizers

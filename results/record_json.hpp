// Reading record files back: text and JSON with RecordError naming the file.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace gaitopt::results {

// A damaged or inconsistent campaign record; the message names the file and what is wrong.
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole file; RecordError naming it when it is missing or not readable.
std::string ReadRecordText(const std::filesystem::path& path);
// The file as JSON; RecordError naming it when it is missing, empty or not JSON.
nlohmann::json ReadRecordJson(const std::filesystem::path& path);
// A field of a record, of the expected JSON type (number_float accepts any number,
// number_unsigned any integer >= 0); RecordError naming the file and the field otherwise.
const nlohmann::json& RecordField(const nlohmann::json& j, const char* key,
                                  nlohmann::json::value_t type, const std::filesystem::path& path);

}  // namespace gaitopt::results

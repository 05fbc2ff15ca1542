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

// Whether a record file is gzip-compressed: its name ends in ".gz" (the shipped fields).
bool IsGzip(const std::filesystem::path& path);
// The whole file, decompressed when IsGzip; RecordError naming it when it is missing, not
// readable or a damaged gzip file.
std::string ReadRecordText(const std::filesystem::path& path);
// The file as JSON; RecordError naming it when it is missing, empty or not JSON.
nlohmann::json ReadRecordJson(const std::filesystem::path& path);
// A field of a record, of the expected JSON type (number_float accepts any number,
// number_unsigned any integer >= 0); RecordError naming the file and the field otherwise.
const nlohmann::json& RecordField(const nlohmann::json& j, const char* key,
                                  nlohmann::json::value_t type, const std::filesystem::path& path);

}  // namespace gaitopt::results

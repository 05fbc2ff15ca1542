#include "results/record_json.hpp"

#include <zlib.h>

#include <fstream>
#include <sstream>

namespace gaitopt::results {

bool IsGzip(const std::filesystem::path& path) { return path.extension() == ".gz"; }

std::string ReadRecordText(const std::filesystem::path& path) {
  if (IsGzip(path)) {
    gzFile in = gzopen(path.c_str(), "rb");
    if (!in) throw RecordError(path.string() + " is missing or not readable");
    std::string text;
    char buffer[1 << 16];
    int n = 0;
    while ((n = gzread(in, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<size_t>(n));
    int code = 0;
    const std::string error = n < 0 ? gzerror(in, &code) : "";
    gzclose(in);
    if (n < 0) throw RecordError(path.string() + " is not a readable gzip file: " + error);
    return text;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RecordError(path.string() + " is missing or not readable");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

nlohmann::json ReadRecordJson(const std::filesystem::path& path) {
  const std::string text = ReadRecordText(path);
  if (text.empty()) throw RecordError(path.string() + " is empty");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw RecordError(path.string() + " is not valid JSON: " + e.what());
  }
}

const nlohmann::json& RecordField(const nlohmann::json& j, const char* key,
                                  nlohmann::json::value_t type, const std::filesystem::path& path) {
  using V = nlohmann::json::value_t;
  const auto it = j.is_object() ? j.find(key) : j.end();
  bool ok = it != j.end();
  if (ok) {
    const V t = it->type();
    if (type == V::number_float) {
      ok = it->is_number();
    } else if (type == V::number_unsigned) {
      ok = it->is_number_unsigned() || (t == V::number_integer && it->get<long long>() >= 0);
    } else if (type == V::number_integer) {
      ok = it->is_number_integer();
    } else {
      ok = t == type;
    }
  }
  if (!ok) {
    throw RecordError(path.string() + ": field '" + key + "' is missing or of the wrong type" +
                      (it != j.end() ? " (" + it->dump() + ")" : ""));
  }
  return *it;
}

}  // namespace gaitopt::results

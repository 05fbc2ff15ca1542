#include "results/transfer_records.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "objective/parse.hpp"
#include "results/files.hpp"
#include "results/record_json.hpp"

namespace gaitopt::results {

namespace {

constexpr const char* kHeader =
    "optimizer,seed,instance,robot,value,penalized,feasible,violation_m,distance_m,sway_m,"
    "min_height_m,failure";
constexpr int kColumns = 12;

// A failure reason as one CSV field (no separators, no line breaks).
std::string Field(std::string text) {
  for (char& c : text)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ';';
  return text;
}

double Number(const std::string& text, bool* ok) {
  if (text.empty()) return std::nan("");
  const auto v = objective::ParseReal(text);
  if (!v) *ok = false;
  return v ? *v : 0.0;
}

}  // namespace

std::string TransferPath(const std::string& campaign) { return campaign + "/transfer.csv"; }

std::string TransferReferencesPath(const std::string& campaign) {
  return campaign + "/transfer_references.csv";
}

std::string TransferCsv(const std::vector<TransferRow>& rows) {
  std::ostringstream out;
  out << kHeader << "\n";
  for (const auto& r : rows) {
    out << r.optimizer << "," << r.seed << "," << r.instance << "," << r.robot << ","
        << CsvNumber(r.value) << "," << CsvNumber(r.penalized) << "," << (r.feasible ? 1 : 0) << ","
        << CsvNumber(r.violation_m) << "," << CsvNumber(r.distance_m) << "," << CsvNumber(r.sway_m)
        << "," << CsvNumber(r.min_height_m) << "," << Field(r.failure) << "\n";
  }
  return out.str();
}

std::vector<TransferRow> ReadTransferCsv(const std::string& campaign) {
  return ReadTransferRows(TransferPath(campaign));
}

std::vector<TransferRow> ReadTransferRows(const std::string& path) {
  std::vector<TransferRow> rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw RecordError(path + ": the header is not the transfer header (" + kHeader + ")");
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::vector<std::string> f;
    std::stringstream fields(line);
    std::string item;
    while (std::getline(fields, item, ',')) f.push_back(item);
    if (!line.empty() && line.back() == ',') f.emplace_back();
    bool ok = f.size() == kColumns;
    TransferRow r;
    if (ok) {
      r.optimizer = f[0];
      const auto seed = objective::ParseInteger(f[1]);
      const auto instance = objective::ParseInteger(f[2]);
      const auto robot = objective::ParseInteger(f[3]);
      ok = seed && instance && robot && *seed >= 0 && *instance >= 0 && *instance <= 10000 &&
           (f[6] == "0" || f[6] == "1");
      if (ok) {
        r.seed = static_cast<std::uint64_t>(*seed);
        r.instance = static_cast<int>(*instance);
        r.robot = *robot;
        r.value = Number(f[4], &ok);
        r.penalized = Number(f[5], &ok);
        r.feasible = f[6] == "1";
        r.violation_m = Number(f[7], &ok);
        r.distance_m = Number(f[8], &ok);
        r.sway_m = Number(f[9], &ok);
        r.min_height_m = Number(f[10], &ok);
        r.failure = f[11];
      }
    }
    if (!ok) {
      throw RecordError(path + ": line " + std::to_string(number) +
                        " is not a transfer row (edited?): remove the file to transfer afresh");
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace gaitopt::results

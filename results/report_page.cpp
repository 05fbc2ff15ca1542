#include "results/report_page.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "objective/gait_encoding.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/parse.hpp"
#include "objective/registry.hpp"
#include "results/campaign_report.hpp"
#include "results/run_files.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;

namespace {

std::string Html(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string Fixed(double v) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// summary.csv as a table (every column, as written).
std::string SummaryTable(const std::string& campaign) {
  const fs::path path = fs::path(campaign) / "summary.csv";
  if (!fs::exists(path)) return "<p>summary.csv is missing (run gaitopt summarize).</p>";
  std::istringstream csv(ReadTextFile(path.string(), "the summary"));
  std::string line, out = "<div class=\"wide\"><table class=\"summary\">";
  bool header = true;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    out += "<tr>";
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ','))
      out += (header ? "<th>" : "<td>") + Html(cell) + (header ? "</th>" : "</td>");
    out += "</tr>\n";
    header = false;
  }
  return out + "</table></div>";
}

}  // namespace

std::optional<objective::InputError> ReportPageSpec::Validate() const {
  if (campaign.empty()) {
    return objective::FieldError("campaign", "", "a campaign folder",
                                 " is empty: expected a campaign folder");
  }
  if (!viewer.replays.empty())
    if (auto problem = viewer.Validate()) return problem;
  return std::nullopt;
}

BestRun FindBestRun(const std::string& campaign) {
  const ReportSpec report = ReadReportSpec(campaign);
  const std::vector<RunRecord> runs = ReadRuns(campaign, report);
  const RunRecord* best = nullptr;
  for (const auto& r : runs) {
    if (!std::isfinite(r.final_best_feasible)) continue;
    if (!best ||
        ReportCost(report, r.final_best_feasible) < ReportCost(report, best->final_best_feasible))
      best = &r;
  }
  if (!best) throw InputError("no finished run of " + campaign + " found a feasible point");
  return {best->optimizer, best->seed, best->final_best_feasible,
          RunFolder(campaign, best->optimizer, best->seed)};
}

objective::GaitSettings CampaignGaitSettings(const std::string& campaign) {
  const nlohmann::json manifest = ReadManifest(campaign);
  const nlohmann::json& config = manifest["config"];
  const objective::ObjectiveEntry* entry =
      objective::FindObjective(config.value("objective", std::string()));
  if (!entry || !entry->walks || entry->objectives != 1)
    throw InputError(campaign + " is a campaign on " + config.value("objective", "?") +
                     ", not on the gait: it has no walk to show");
  objective::Settings kv;
  const nlohmann::json settings = config.value("objective_settings", nlohmann::json::object());
  for (const auto& [key, value] : settings.items())
    kv.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
  return objective::GaitSettingsFrom(kv, nullptr);
}

std::string ReportPageHtml(const ReportPageSpec& spec) {
  if (auto problem = spec.Validate()) throw InputError(*problem);
  if (!fs::exists(fs::path(spec.campaign) / "manifest.json"))
    throw InputError("'" + spec.campaign + "' is not a campaign folder (no manifest.json)");
  const nlohmann::json manifest = ReadManifest(spec.campaign);
  const ReportSpec report = ReadReportSpec(spec.campaign);
  const std::vector<RunRecord> runs = ReadRuns(spec.campaign, report);
  const nlohmann::json& config = manifest["config"];
  const long seeds = config.value("seeds", 0L);
  size_t expected = report.optimizers.size() * static_cast<size_t>(seeds), recorded = 0;
  for (const auto& name : report.optimizers) recorded += RunsOf(runs, name).size();
  const std::string status =
      recorded >= expected
          ? "complete: " + std::to_string(recorded) + " of " + std::to_string(expected) + " runs"
          : "unfinished: " + std::to_string(recorded) + " of " + std::to_string(expected) + " runs";
  std::string title = "gaitopt campaign " + fs::path(spec.campaign).filename().string();
  if (fs::path(spec.campaign).filename().empty())
    title = "gaitopt campaign " + fs::path(spec.campaign).parent_path().filename().string();

  // Optimizers ranked by median final value (as the ranked table).
  std::vector<std::pair<std::string, FinalStats>> ranked;
  for (const auto& name : report.optimizers) {
    if (RunsOf(runs, name).empty()) continue;
    ranked.emplace_back(name, SummarizeFinals(report, runs, name));
  }
  std::stable_sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
    return ReportCost(report, a.second.median) < ReportCost(report, b.second.median);
  });

  std::ostringstream page;
  WalkViewerParts viewer;
  if (!spec.viewer.replays.empty()) viewer = WalkViewer(spec.viewer);
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << Html(title) << "</title>\n<style>\n"
       << "body { font: 14px sans-serif; margin: 16px auto; max-width: 1100px; color: #222; }\n"
       << "table { border-collapse: collapse; font-size: 12px; }\n"
       << "td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }\n"
       << "td:first-child, th:first-child { text-align: left; }\n"
       << ".wide { overflow-x: auto; } img { max-width: 100%; }\n"
       << "pre { background: #f6f6f6; padding: 8px; overflow-x: auto; font-size: 12px; }\n"
       << "#gaitopt-viewer { position: relative; height: 480px; border: 1px solid #bbb; }\n"
       << viewer.css << "</style>\n</head>\n<body>\n";
  page << "<h1>" << Html(title) << "</h1>\n<p id=\"status\">" << Html(config.value("objective", ""))
       << " (n = " << report.dimension << "), budget " << report.budget << ", " << seeds
       << " seeds, " << report.optimizers.size() << " optimizers; " << Html(status) << "</p>\n";

  page << "<h2>Ranking</h2>\n<table id=\"ranking\"><tr><th>rank</th><th>optimizer</th><th>runs"
          "</th><th>feasible</th><th>median</th><th>IQR</th><th>best</th><th>worst</th></tr>\n";
  for (size_t k = 0; k < ranked.size(); ++k) {
    const FinalStats& s = ranked[k].second;
    page << "<tr><td>" << k + 1 << "</td><td class=\"optimizer\">" << Html(ranked[k].first)
         << "</td><td>" << s.runs << "</td><td>" << s.feasible << "</td><td>" << Fixed(s.median)
         << "</td><td>" << Fixed(s.iqr) << "</td><td>" << Fixed(s.best) << "</td><td>"
         << Fixed(s.worst) << "</td></tr>\n";
  }
  page << "</table>\n<h3>Ranked table with significance (Holm-corrected Mann-Whitney)</h3>\n<pre>"
       << Html(RankedTable(report, runs)) << "</pre>\n";
  page << "<h3>Pairwise statistics</h3>\n<div class=\"wide\"><table class=\"pairs\"><tr><th>a"
          "</th><th>b</th><th>p</th><th>Holm p</th><th>significant</th><th>A12</th></tr>\n";
  for (const PairStats& p : Pairwise(report, runs)) {
    page << "<tr><td>" << Html(p.a) << "</td><td>" << Html(p.b) << "</td><td>" << Fixed(p.test.p)
         << "</td><td>" << Fixed(p.p_holm) << "</td><td>" << (p.p_holm < 0.05 ? "yes" : "no")
         << "</td><td>" << Fixed(p.a12) << "</td></tr>\n";
  }
  page << "</table></div>\n<h3>summary.csv</h3>\n" << SummaryTable(spec.campaign) << "\n";

  page << "<h2>Figures</h2>\n";
  for (const char* name : {"convergence.png", "final.png", "ecdf.png"}) {
    const fs::path path = fs::path(spec.campaign) / name;
    if (fs::exists(path)) {
      page << "<p><img alt=\"" << name << "\" src=\"data:image/png;base64,"
           << Base64(ReadTextFile(path.string(), "the figure")) << "\"></p>\n";
    } else {
      page << "<p>" << name << " is not drawn (run gaitopt plot " << Html(spec.campaign)
           << ").</p>\n";
    }
  }
  if (!spec.viewer.replays.empty()) {
    page << "<h2>The best gait</h2>\n<div id=\"gaitopt-viewer\"></div>\n" << viewer.scripts << "\n";
  }
  nlohmann::json identity = manifest.value("context", nlohmann::json::object());
  page << "<h2>Configuration</h2>\n<pre>" << Html(config.dump(2)) << "</pre>\n"
       << "<h2>Identity</h2>\n<pre>" << Html(identity.dump(2)) << "</pre>\n<pre>"
       << Html(nlohmann::json({{"status", manifest.value("status", "")},
                               {"start_time", manifest.value("start_time", "")},
                               {"end_time", manifest.value("end_time", "")},
                               {"libraries", manifest.value("libraries", nlohmann::json())}})
                   .dump(2))
       << "</pre>\n</body>\n</html>\n";
  return page.str();
}

size_t WriteReportPage(const ReportPageSpec& spec, const std::string& out) {
  if (fs::exists(out))
    throw InputError("'" + out + "' exists: results are never overwritten (choose a new file)");
  const fs::path parent = fs::path(out).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw InputError("the folder of '" + out + "' does not exist");
  const std::string page = ReportPageHtml(spec);
  WriteFileAtomically(out, page);
  return page.size();
}

}  // namespace gaitopt::results

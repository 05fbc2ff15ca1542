// The report page's tables and lists as HTML fragments, from the library's statistics: the ranked
// table, the comparisons with a control (AgainstControl, as summarize --control), the ERT at the
// campaign's targets, the hypervolume and IGD+ of a two-objective campaign, the configuration
// and the identity. Numbers in tables are rounded for reading (ReadableNumber); the settings and
// the identity are shown as recorded.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/run_folder.hpp"

namespace gaitopt::results {

/// The most significant digits a number of a report table shows.
inline constexpr int kMaxTableDigits = 6;

/// Text with <, >, & and " escaped for HTML.
std::string HtmlText(const std::string& text);

/// Text inlined in a <script> element: every "</" written "<\/", so the text cannot close the
/// element early (a JavaScript string or comment reads the same).
std::string ScriptSafe(std::string text);

/// JSON inlined in <script type="application/json">: every '<' written \u003c (in JSON it
/// occurs only inside strings, where the escape reads the same).
std::string JsonScriptSafe(const std::string& json);

/// Checks that a page's shipped parts can be read: `chart_dir`/chart.min.js (InputError naming the
/// path and the Debian package) and each of `names` in `parts_dir` ("the <page>'s NAME is missing
/// from DIR").
void CheckPageParts(const std::string& chart_dir, const std::string& parts_dir,
                    const std::vector<std::string>& names, const std::string& page);

/// A number for reading: `digits` (1 to kMaxTableDigits, else clamped) significant digits,
/// trailing zeros dropped, an exponent without '+' or leading zeros ("1.235e4", "1e-8"); "-" when
/// not finite.
std::string ReadableNumber(double v, int digits = 4);

/// The ranked table (id "ranking"): rank, optimizer, runs, feasible runs, median, IQR, best and
/// worst final value, and the optimizers each one beats (two-sided Mann-Whitney U on the final
/// values, Holm over every pair: Pairwise). `controls` are marked.
std::string RankingTableHtml(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                             const std::vector<std::string>& controls);

/// One table (class "control") per control: each other optimizer's median, p, Holm p over the
/// k - 1 pairs with the control (AgainstControl), A12 and the verdict, headed by what it is.
/// `chosen` says why the control is the control ("named with --control", ...).
std::string ControlTablesHtml(const ReportSpec& spec, const std::vector<RunRecord>& runs,
                              const std::vector<std::string>& controls, const std::string& chosen);

/// The ERT table (id "ert") at the campaign's targets, from the plot data's per-optimizer
/// "targets" (AddReportCurves): per target the ERT and successes/runs.
std::string ErtTableHtml(const nlohmann::json& plot_data);

/// A two-objective campaign's table (id "hypervolume"): per optimizer the median, IQR and best
/// final hypervolume (HypervolumeView) and median final IGD+ (IgdPlusView); "" otherwise.
std::string HypervolumeTableHtml(const ReportSpec& spec, const std::vector<RunRecord>& runs);

/// The configuration (a list, id "configuration"): objective, dimension, sense, budget, seeds,
/// targets, optimizers; their options and the objective's settings as recorded.
std::string ConfigurationHtml(const nlohmann::json& manifest, const ReportSpec& spec);

/// The identity (a list, id "identity"): version, commit, build, command, host, dates, status,
/// sessions and libraries, as the manifest records them.
std::string IdentityHtml(const nlohmann::json& manifest);

}  // namespace gaitopt::results

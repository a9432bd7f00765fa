// Implementation of `clod doe analyze` and `clod doe design` (file I/O and
// presentation only; the statistics live in src/doe).
#include "app/cmd_doe.hpp"

#include <CLI/CLI.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "doe/anova.hpp"
#include "doe/box_behnken.hpp"
#include "doe/central_composite.hpp"
#include "doe/csv.hpp"
#include "doe/equation.hpp"
#include "doe/error.hpp"
#include "doe/factorial.hpp"
#include "doe/json_report.hpp"
#include "doe/levels.hpp"
#include "doe/optimize.hpp"
#include "doe/plackett_burman.hpp"
#include "doe/reduction.hpp"
#include "doe/report.hpp"
#include "doe/screening.hpp"
#include "io/json_text.hpp"

namespace {

using namespace clod::doe;

struct AnalyzeArgs {
  std::string table;
  std::string factors;
  std::string response;
  std::string model = "linear";
  std::string error_from;
  bool reduce = false;
  double alpha = 0.05;
  bool no_hierarchy = false;
  std::string ss = "partial";
  double target = 0.0;
  std::vector<double> bounds;
  double tolerance = 0.01;
  int solutions = 5;
  std::uint64_t seed = 1;
  std::string levels;
  bool json = false;
  bool csv = false;
  CLI::Option* target_option = nullptr;
};

struct DesignArgs {
  std::string type;
  std::string factors;
  int runs = 0;
  std::string alpha = "rotatable";
  int center = -1;
  int fraction = 0;
  std::uint64_t seed = 1;
  bool randomize = false;
  std::string levels;
  std::string out;
  CLI::Option* runs_option = nullptr;
  CLI::Option* alpha_option = nullptr;
  CLI::Option* fraction_option = nullptr;
  CLI::Option* seed_option = nullptr;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file; check the path and the permissions");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

// Rethrows a statistics error with the table's file name in front.
[[noreturn]] void rethrow_for(const std::string& file, const Error& e) {
  const std::string what = e.what();
  if (what.rfind(file + ":", 0) == 0) throw e;
  throw Error(file + ": " + what);
}

bool is_identity(const std::vector<FactorLevels>& levels) {
  for (const auto& l : levels) {
    if (l.centre != 0.0 || l.step != 1.0) return false;
  }
  return true;
}

// Levels from --levels, else from `<factor>_actual` columns of the table.
std::vector<FactorLevels> table_levels(const CsvTable& t, const std::vector<std::string>& factors,
                                       const Eigen::MatrixXd& x, const std::string& spec) {
  if (!spec.empty()) return levels_for(factors, parse_levels(spec));
  std::vector<FactorLevels> levels = identity_levels(factors);
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const std::string col = factors[j] + "_actual";
    if (!has_column(t, col)) continue;
    try {
      levels[j] = infer_levels(factors[j], x.col(static_cast<Eigen::Index>(j)),
                               numeric_column(t, col, "actual level"));
    } catch (const Error& e) {
      rethrow_for(t.source, e);
    }
  }
  return levels;
}

void print_analysis_markdown(std::ostream& out, const Analysis& a, const std::string& response,
                             const std::vector<FactorLevels>& levels) {
  out << to_markdown(anova_table(a)) << '\n';
  out << to_markdown(fit_statistics_table(a)) << '\n';
  out << to_markdown(coefficient_table(a)) << '\n';
  const auto& spec = a.fit.spec;
  const auto& b = a.fit.ls.coefficients;
  out << "Equation in coded units:\n\n    "
      << format_equation(coded_polynomial(spec, b), response, 4) << "\n\n";
  if (!is_identity(levels)) {
    out << "Equation in actual units:\n\n    "
        << format_equation(actual_polynomial(spec, b, levels), response, -1) << "\n\n";
  }
}

void run_analyze(const AnalyzeArgs& args) {
  const std::string& file = args.table;
  const CsvTable t = parse_csv(read_file(file), file);

  const std::vector<std::string> factors = split_list(args.factors);
  const std::vector<std::string> dummies = split_list(args.error_from);
  if (factors.empty()) {
    throw Error("--factors: name the factor columns of " + file + ", e.g. --factors X2,X3,X5,X7");
  }
  std::set<std::string> seen;
  for (const auto& f : factors) {
    if (!seen.insert(f).second) throw Error("--factors: '" + f + "' is listed twice");
  }
  for (const auto& d : dummies) {
    if (!seen.insert(d).second) {
      throw Error("--error-from: '" + d + "' is also a factor (or listed twice); dummy columns " +
                  "must be distinct from the --factors columns");
    }
  }
  if (seen.count(args.response)) {
    throw Error("--response: '" + args.response + "' is also listed as a factor column");
  }
  const ModelOrder order = parse_model_order(args.model);
  if (!dummies.empty() && order != ModelOrder::linear) {
    throw Error(
        "--error-from estimates the error of a main-effects (screening) model; use it "
        "with --model linear");
  }
  SumOfSquares ss_type = SumOfSquares::partial;
  if (args.ss == "sequential") {
    ss_type = SumOfSquares::sequential;
  } else if (args.ss != "partial") {
    throw Error("--ss '" + args.ss + "': use partial (Type III) or sequential (Type I)");
  }

  const Eigen::MatrixXd x = numeric_columns(t, factors, "factor");
  const Eigen::VectorXd y = numeric_column(t, args.response, "response");
  const Eigen::MatrixXd xd = numeric_columns(t, dummies, "dummy factor");
  const ModelSpec spec = make_model(factors, order);
  const int n = static_cast<int>(y.size());
  // Responses the statistics cannot use: non-finite, too large to square, or all equal (an
  // ANOVA of round-off would report noise as significant terms).
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      throw Error(file + ": response '" + args.response + "' of run " + std::to_string(i + 1) +
                  " is not a finite number; fix or remove that run");
    }
  }
  if (n > 0) {
    const double mean = y.mean();
    const double total = (y.array() - mean).square().sum();
    if (!std::isfinite(total)) {
      throw Error(file + ": responses of '" + args.response + "' are too large to square (up to " +
                  std::to_string(y.cwiseAbs().maxCoeff()) + "); rescale the column");
    }
    const double scale = std::max(1.0, std::fabs(mean));
    if (y.maxCoeff() - y.minCoeff() <= 1e-12 * scale) {
      throw Error(file + ": every response of '" + args.response + "' is " + std::to_string(mean) +
                  ": no variation, so there is nothing to analyse (no term can be significant)");
    }
  }
  if (n < spec.parameter_count() || (args.reduce && n == spec.parameter_count())) {
    std::ostringstream msg;
    msg << file << ": the " << model_order_name(order) << " model of " << factors.size()
        << " factors has " << spec.parameter_count() << " coefficients but the table has only " << n
        << " runs"
        << (n == spec.parameter_count() ? " (no degrees of freedom left for the error)" : "")
        << "; add runs or choose a smaller model (--model linear or --model interaction)";
    throw Error(msg.str());
  }
  const std::vector<FactorLevels> levels = table_levels(t, factors, x, args.levels);

  std::optional<Screening> screening;
  Analysis full;
  std::optional<Reduction> reduction;
  AnovaOptions options;
  options.ss = ss_type;
  if (!dummies.empty()) {
    Eigen::MatrixXd all(x.rows(), x.cols() + xd.cols());
    all << x, xd;
    options.replicate_settings = all;
  }
  try {
    if (!dummies.empty()) {
      screening = analyze_screening(factors, dummies, x, xd, y, ss_type);
      full = screening->analysis;
    } else {
      full = analyze(spec, x, y, options);
    }
    if (args.reduce) {
      ReductionOptions ro;
      ro.alpha = args.alpha;
      ro.hierarchy = !args.no_hierarchy;
      reduction = reduce_backward(spec, x, y, options, ro);
    }
  } catch (const Error& e) {
    rethrow_for(file, e);
  }
  const Analysis& final_model = reduction ? reduction->analysis : full;

  std::optional<TargetSearch> search;
  TargetOptions topt;
  if (args.target_option && args.target_option->count() > 0) {
    if (!std::isfinite(args.target)) throw Error("--target must be a finite number");
    if (!std::isfinite(args.tolerance) || !(args.tolerance > 0.0)) {
      throw Error("--tolerance must be a positive number");
    }
    if (args.solutions < 1 || args.solutions > 1000) {
      throw Error("--solutions must lie in 1..1000");
    }
    for (double b : args.bounds) {
      if (!std::isfinite(b)) throw Error("--bounds must be finite numbers");
    }
    topt.target = args.target;
    topt.tolerance = args.tolerance;
    topt.seed = args.seed;
    topt.max_solutions = args.solutions;
    const auto k = static_cast<Eigen::Index>(factors.size());
    if (!args.bounds.empty()) {
      if (args.bounds.size() != 2 || !(args.bounds[0] < args.bounds[1])) {
        throw Error("--bounds: give the coded lower and upper bound, e.g. --bounds -2,2");
      }
      topt.lower = Eigen::VectorXd::Constant(k, args.bounds[0]);
      topt.upper = Eigen::VectorXd::Constant(k, args.bounds[1]);
    } else {
      topt.lower = x.colwise().minCoeff().transpose();
      topt.upper = x.colwise().maxCoeff().transpose();
    }
    const auto& fspec = final_model.fit.spec;
    const Eigen::VectorXd b = final_model.fit.ls.coefficients;
    search = solve_for_target(
        [&](const Eigen::VectorXd& p) { return predict(fspec, b, p.transpose()); }, topt);
  }

  if (args.json) {
    const auto j = analysis_json(final_model, levels, search ? &search->solutions : nullptr);
    std::cout << clod::json_text(j, 2) << '\n';
    return;
  }
  if (args.csv) {
    std::cout << to_csv(anova_table(final_model));
    return;
  }

  std::ostream& out = std::cout;
  out << "# Analysis of " << args.response << ": " << model_order_name(order) << " model (" << file
      << ", " << n << " runs)\n\n";
  if (screening) {
    out << "## Main effects\n\n" << to_markdown(effects_table(*screening)) << '\n';
    out << "Error: the dummy factors " << join(dummies)
        << " pooled (SS = " << format_fixed(screening->dummy_error.ss)
        << ", df = " << screening->dummy_error.df << ").\n\n";
  }
  out << "## " << (reduction ? "Full model: analysis" : "Analysis") << " of variance ("
      << (ss_type == SumOfSquares::partial ? "partial sums of squares, Type III"
                                           : "sequential sums of squares, Type I")
      << ")\n\n";
  print_analysis_markdown(out, full, args.response, levels);
  if (reduction) {
    out << "## Reduced model (backward elimination, alpha = " << args.alpha
        << (args.no_hierarchy ? "" : ", hierarchical") << ")\n\n";
    if (reduction->removed.empty()) {
      out << "No term was removed.\n\n";
    } else {
      out << to_markdown(removed_terms_table(*reduction)) << '\n';
    }
    print_analysis_markdown(out, reduction->analysis, args.response, levels);
  }
  if (search) {
    out << "## Settings for " << args.response << " = " << topt.target << " (tolerance "
        << topt.tolerance << ", coded bounds";
    for (Eigen::Index j = 0; j < topt.lower.size(); ++j) {
      out << ' ' << factors[static_cast<std::size_t>(j)] << " [" << topt.lower[j] << ", "
          << topt.upper[j] << "]";
    }
    out << ")\n\n";
    if (search->solutions.empty()) {
      out << "No setting inside the bounds reaches the target; the closest prediction is "
          << format_fixed(search->closest.predicted) << ".\n";
    } else {
      out << to_markdown(solutions_table(search->solutions, levels));
    }
  }
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

void run_design(const DesignArgs& args) {
  const std::string& type = args.type;
  std::vector<std::string> names;
  int k = 0;
  if (all_digits(args.factors)) {
    // from_chars, not std::stoi: 99999999999 factors is an error to name, not "stoi".
    const char* end = args.factors.data() + args.factors.size();
    if (std::from_chars(args.factors.data(), end, k).ec != std::errc() || k > 1000) {
      throw Error("--factors " + args.factors + ": at most 1000 factors");
    }
  } else {
    names = split_list(args.factors);
    k = static_cast<int>(names.size());
  }
  if (k < 1) throw Error("--factors: give a number of factors or their names, e.g. X2,X3,X5,X7");
  auto only_for = [&](CLI::Option* opt, const char* flag, std::initializer_list<const char*> ok) {
    if (!opt || opt->count() == 0) return;
    for (const char* o : ok) {
      if (type == o) return;
    }
    throw Error(std::string(flag) + " does not apply to " + type + " designs");
  };
  only_for(args.runs_option, "--runs", {"pb"});
  only_for(args.alpha_option, "--alpha", {"ccd"});
  only_for(args.fraction_option, "--fraction", {"ccd", "factorial"});

  Design d;
  std::string summary;
  if (type == "pb") {
    d = plackett_burman(k, args.runs, names);
    if (args.center > 0) d = with_centre_points(d, args.center);
    summary = "Plackett-Burman, " + std::to_string(d.runs()) + " runs";
  } else if (type == "ccd") {
    const Alpha alpha = parse_alpha(args.alpha);
    const int centre = args.center < 0 ? 6 : args.center;
    d = central_composite(k, alpha, centre, args.fraction, names);
    std::ostringstream s;
    s << "central composite, alpha = " << alpha_value(alpha, 1 << (k - args.fraction)) << ", "
      << centre << " centre points";
    summary = s.str();
  } else if (type == "bbd") {
    d = box_behnken(k, args.center, names);
    summary = "Box-Behnken";
  } else if (type == "factorial") {
    d = fractional_factorial(k, args.fraction, names);
    if (args.center > 0) d = with_centre_points(d, args.center);
    if (args.fraction > 0) {
      const auto gens = standard_generators(k, args.fraction);
      summary = "2^(" + std::to_string(k) + "-" + std::to_string(args.fraction) +
                ") fractional factorial, generators " + join(gens) + ", resolution " +
                std::to_string(resolution(k, gens));
    } else {
      summary = "2^" + std::to_string(k) + " full factorial";
    }
  } else {
    throw Error("design type '" + type + "': use pb, ccd, bbd or factorial");
  }
  if (args.randomize || (args.seed_option && args.seed_option->count() > 0)) {
    d = randomized(d, args.seed);
    summary += ", randomised (seed " + std::to_string(args.seed) + ")";
  }
  TextTable table = design_table(d, {});
  if (!args.levels.empty()) {
    // `<name>_actual` columns for the factors that have levels, in factor order.
    const auto given = parse_levels(args.levels);
    const auto all = levels_for(d.factors, given);
    for (std::size_t j = 0; j < d.factors.size(); ++j) {
      bool has = false;
      for (const auto& g : given) has = has || g.name == d.factors[j];
      if (!has) continue;
      table.header.push_back(d.factors[j] + "_actual");
      for (int i = 0; i < d.runs(); ++i) {
        table.rows[static_cast<std::size_t>(i)].push_back(
            format_data(all[j].to_actual(d.coded(i, static_cast<Eigen::Index>(j)))));
      }
    }
  }
  const std::string csv = to_csv(table);
  if (args.out == "-") {
    std::cout << csv;
    std::cerr << "design: " << summary << ", " << d.runs() << " runs\n";
    return;
  }
  std::ofstream f(args.out, std::ios::binary);
  if (!f) throw Error(args.out + ": cannot write the file; check that the directory exists");
  f << csv;
  f.close();
  if (!f) throw Error(args.out + ": writing the file failed");
  std::cout << "wrote " << d.runs() << " runs (" << summary << ") to " << args.out << '\n';
}

}  // namespace

namespace clod {

void register_doe_command(CLI::App& app) {
  CLI::App* doe = app.add_subcommand(
      "doe", "Design of experiments: screening and response-surface designs, ANOVA, optimisation");
  doe->require_subcommand(1);

  auto a = std::make_shared<AnalyzeArgs>();
  CLI::App* analyze_cmd = doe->add_subcommand(
      "analyze", "Fit a polynomial model to a table of results and print its ANOVA");
  analyze_cmd
      ->add_option("table", a->table,
                   "CSV table: header row, one column per factor "
                   "(coded levels) and one response column")
      ->required();
  analyze_cmd->add_option("--factors", a->factors, "Factor columns, comma separated")->required();
  analyze_cmd->add_option("--response", a->response, "Response column")->required();
  analyze_cmd->add_option("--model", a->model, "linear, interaction or quadratic")
      ->capture_default_str();
  analyze_cmd->add_option("--error-from", a->error_from,
                          "Dummy factor columns whose pooled SS is the error (screening)");
  analyze_cmd->add_flag("--reduce", a->reduce, "Backward elimination of non-significant terms");
  analyze_cmd->add_option("--alpha", a->alpha, "Significance level for --reduce")
      ->capture_default_str();
  analyze_cmd->add_flag("--no-hierarchy", a->no_hierarchy,
                        "Let --reduce remove terms contained in remaining terms");
  analyze_cmd->add_option("--ss", a->ss, "partial (Type III) or sequential (Type I)")
      ->capture_default_str();
  a->target_option =
      analyze_cmd->add_option("--target", a->target, "Find factor settings giving this response");
  analyze_cmd
      ->add_option("--bounds", a->bounds,
                   "Coded bounds for --target, e.g. -2,2 "
                   "(default: the range of the table)")
      ->delimiter(',')
      ->expected(2);
  analyze_cmd->add_option("--tolerance", a->tolerance, "Accepted |prediction - target|")
      ->capture_default_str();
  analyze_cmd->add_option("--solutions", a->solutions, "Number of distinct solutions")
      ->capture_default_str();
  analyze_cmd->add_option("--seed", a->seed, "Seed of the optimiser's random starts")
      ->capture_default_str();
  analyze_cmd->add_option("--levels", a->levels,
                          "Actual levels: name:low:high or name@centre:step, comma separated "
                          "(default: from <factor>_actual columns)");
  analyze_cmd->add_flag("--json", a->json, "Print one JSON object");
  analyze_cmd->add_flag("--csv", a->csv, "Print the ANOVA table as CSV");
  analyze_cmd->callback([a] { run_analyze(*a); });

  auto d = std::make_shared<DesignArgs>();
  CLI::App* design_cmd = doe->add_subcommand("design", "Write a design table as CSV");
  design_cmd->add_option("type", d->type, "pb, ccd, bbd or factorial")
      ->required()
      ->check(CLI::IsMember({"pb", "ccd", "bbd", "factorial"}));
  design_cmd->add_option("--factors", d->factors, "Number of factors or their names")->required();
  d->runs_option = design_cmd->add_option("--runs", d->runs, "Plackett-Burman runs (8..24)");
  d->alpha_option =
      design_cmd->add_option("--alpha", d->alpha, "CCD axial distance: rotatable, face or a value");
  design_cmd->add_option("--center", d->center,
                         "Centre points (default: ccd 6, bbd Box-Behnken's, others 0)");
  d->fraction_option = design_cmd->add_option("--fraction", d->fraction, "p of a 2^(k-p) fraction");
  d->seed_option = design_cmd->add_option("--seed", d->seed, "Seed for the random run order");
  design_cmd->add_flag("--randomize", d->randomize, "Randomise the run order");
  design_cmd->add_option("--levels", d->levels,
                         "Actual levels: name:low:high or name@centre:step, comma separated");
  design_cmd->add_option("--out", d->out, "Output CSV file ('-' for stdout)")->required();
  design_cmd->callback([d] { run_design(*d); });
}

}  // namespace clod

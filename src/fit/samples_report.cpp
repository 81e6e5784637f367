#include "fit/samples_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "fit/params_yaml.hpp"

namespace stemsim {

namespace {

std::string num(double v) { return fmt::format("{:.8g}", v); }

std::string dist_name(const ParameterColumn& c) {
  if (!c.fitted) return "constant (not fitted everywhere)";
  return c.lognormal ? "lognormal" : "normal";
}

double column_mean(const std::vector<ParameterColumn>& cols, const std::string& key,
                   double fallback) {
  for (const ParameterColumn& c : cols)
    if (c.key == key) return c.mean;
  return fallback;
}

}  // namespace

std::string samples_table_text(const std::vector<std::string>& names,
                               const std::vector<ParameterColumn>& cols) {
  std::size_t w = 6;
  for (const auto& n : names) w = std::max(w, n.size());
  std::ostringstream s;
  s << fmt::format("{:<{}}", "sample", w);
  for (const ParameterColumn& c : cols) s << fmt::format(" {:>15}", c.name);
  s << "\n" << fmt::format("{:<{}}", "", w);
  for (const ParameterColumn& c : cols) s << fmt::format(" {:>15}", "(" + c.unit + ")");
  s << "\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    s << fmt::format("{:<{}}", names[i], w);
    for (const ParameterColumn& c : cols) s << fmt::format(" {:>15.6g}", c.values[i]);
    s << "\n";
  }
  auto row = [&](const char* label, auto value) {
    s << fmt::format("{:<{}}", label, w);
    for (const ParameterColumn& c : cols) s << fmt::format(" {:>15}", value(c));
    s << "\n";
  };
  row("mean", [](const ParameterColumn& c) { return fmt::format("{:.6g}", c.mean); });
  row("sd", [](const ParameterColumn& c) { return fmt::format("{:.3g}", c.sd); });
  row("se mean", [](const ParameterColumn& c) {  // standard error of the mean, sd / sqrt(n)
    return fmt::format("{:.3g}",
                       c.sd / std::sqrt(double(std::max<std::size_t>(c.values.size(), 1))));
  });
  row("cv %", [](const ParameterColumn& c) {
    return c.mean != 0.0 ? fmt::format("{:.3g}", 100.0 * c.sd / std::abs(c.mean)) : "-";
  });
  row("skewness", [](const ParameterColumn& c) { return fmt::format("{:.2f}", c.skewness); });
  row("dist", [](const ParameterColumn& c) {
    return c.fitted ? std::string(c.lognormal ? "lognormal" : "normal") : "constant";
  });
  return s.str();
}

std::string correlation_text(const std::vector<ParameterColumn>& cols,
                             const std::vector<std::vector<double>>& r) {
  std::ostringstream s;
  std::vector<std::size_t> fitted;
  for (std::size_t k = 0; k < cols.size(); ++k)
    if (cols[k].fitted && cols[k].sd > 0.0) fitted.push_back(k);
  s << "correlation of the fitted parameters across samples (Pearson r):\n";
  s << fmt::format("{:>16}", "");
  for (const std::size_t b : fitted) s << fmt::format(" {:>8.8}", cols[b].name);
  s << "\n";
  for (const std::size_t a : fitted) {
    s << fmt::format("{:>16}", cols[a].name);
    for (const std::size_t b : fitted) s << fmt::format(" {:>8.3f}", r[a][b]);
    s << "\n";
  }
  const std::vector<CorrelatedPair> pairs = correlated_pairs(cols, r);
  if (pairs.empty()) s << fmt::format("no pair with |r| > {}\n", kStrongCorrelation);
  for (const CorrelatedPair& p : pairs)
    s << fmt::format(
        "correlated: {} and {} (r = {:.3f}): sampling them independently "
        "misrepresents the spread of the law\n",
        cols[p.a].name, cols[p.b].name, p.r);
  if (!cols.empty() && cols.front().values.size() < 10)
    s << fmt::format("note: {} samples only: r is uncertain (|r| > 0.7 can arise by chance)\n",
                     cols.front().values.size());
  return s.str();
}

std::string mean_params_yaml(const std::vector<ContactFit>& fits,
                             const std::vector<std::string>& files,
                             const std::vector<ParameterColumn>& cols,
                             const std::string& comments) {
  std::ostringstream y;
  y << fmt::format(
      "# Contact parameters fitted by `stemsim fit` (stemsim {}): the MEAN of {} "
      "samples\n",
      STEMSIM_VERSION, fits.size());
  for (const auto& f : files) y << "#   " << f << "\n";
  y << as_comments(comments);
  CurveSpec c;
  c.k_e = column_mean(cols, "loading.curve.k_e", 0.0);
  c.f_y = column_mean(cols, "loading.curve.f_y", 0.0);
  c.k_p = column_mean(cols, "loading.curve.k_p", 0.0);
  c.d_touch = column_mean(cols, "loading.curve.d_touch", 0.0);
  c.k_d = column_mean(cols, "loading.curve.k_d", 0.0);
  PlasticitySpec p;
  p.elastic_limit = column_mean(cols, "plasticity.elastic_limit", 0.0);
  p.lambda_p = column_mean(cols, "plasticity.lambda_p", 0.0);
  p.unload_exponent = column_mean(cols, "plasticity.unload_exponent", 1.0);
  DamageFit damage;
  damage.found =
      std::all_of(fits.begin(), fits.end(), [](const ContactFit& f) { return f.damage.found; });
  if (damage.found) {
    damage.crack_deformation = column_mean(cols, "damage.crack_deformation", 0.0);
    damage.damaged_set = std::all_of(fits.begin(), fits.end(),
                                     [](const ContactFit& f) { return f.damage.damaged_set; });
    if (damage.damaged_set) {  // field-wise means of the damaged sets
      const double n = double(fits.size());
      for (const ContactFit& f : fits) {
        damage.curve.k_e += f.damage.curve.k_e / n;
        damage.curve.f_y += f.damage.curve.f_y / n;
        damage.curve.k_p += f.damage.curve.k_p / n;
        damage.curve.d_touch += f.damage.curve.d_touch / n;
        damage.curve.k_d += f.damage.curve.k_d / n;
        damage.plasticity.elastic_limit += f.damage.plasticity.elastic_limit / n;
        damage.plasticity.lambda_p += f.damage.plasticity.lambda_p / n;
        damage.plasticity.unload_exponent += f.damage.plasticity.unload_exponent / n;
      }
    }
  }
  y << contact_block_yaml(c, p, damage);
  return y.str();
}

std::string distributions_yaml(const std::vector<std::string>& files,
                               const std::vector<ParameterColumn>& cols) {
  std::ostringstream y;
  y << fmt::format(
      "# Distributions of the contact parameters over {} samples (`stemsim fit "
      "--distributions`, stemsim {}):\n",
      files.size(), STEMSIM_VERSION);
  for (const auto& f : files) y << "#   " << f << "\n";
  y << "# Each parameter as {dist: normal|lognormal, mean, sd} (the scenario's distribution\n"
       "# syntax; lognormal where every value is positive and the sample skewness > 0.5; sd with\n"
       "# n - 1). A params file: name it in a scenario's contact entry and every stem draws its\n"
       "# own parameters (independently: the correlations reported in the params file next to\n"
       "# it, which holds the means, are not carried).\n";
  std::map<std::string, std::vector<const ParameterColumn*>> blocks;  // "loading.curve" -> cols
  std::vector<std::string> order;
  for (const ParameterColumn& c : cols) {
    const std::string block = c.key.substr(0, c.key.rfind('.'));
    if (!blocks.count(block)) order.push_back(block);
    blocks[block].push_back(&c);
  }
  y << "model: plastic\n";
  for (const std::string& block : order) {
    std::string indent;
    std::size_t start = 0;
    while (true) {  // "loading.curve" -> "loading:\n  curve:\n"
      const std::size_t dot = block.find('.', start);
      y << indent << block.substr(start, dot - start) << ":\n";
      indent += "  ";
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    for (const ParameterColumn* c : blocks[block]) {
      if (!c->fitted || !(c->sd > 0.0))
        y << fmt::format("{}{}: {}  # {}, constant: {}\n", indent, c->name, num(c->mean), c->unit,
                         c->fitted ? "no spread" : "not fitted in every sample");
      else
        y << fmt::format("{}{}: {{dist: {}, mean: {}, sd: {}}}  # {}\n", indent, c->name,
                         dist_name(*c), num(c->mean), num(c->sd), c->unit);
    }
  }
  return y.str();
}

}  // namespace stemsim

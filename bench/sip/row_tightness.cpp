// The tightness of the certified enclosures per row family (issue 30's table, docs/reproduction.md
// "Enclosure tightness per row family"): for each problem, the motion a new user's optimiser
// sees first — a grid plan with 20 instants (not certified), or the problem's certified plan —
// then every row on every interval: width(Taylor enclosure, order 10 rigorous) / width(range of
// dense double samples, 400 per interval). The sampled range is inside the true range, so the
// ratio is an upper bound of the overestimation; rows whose sampled range is narrower than
// 1e-9 of the row's scale are left out (a constant row has no meaningful ratio).
//
// Usage: sip_row_tightness [grid|certified] PROBLEM.yaml ...
// Prints per problem and row family: rows x intervals measured, median and worst ratio, the
// worst row and interval; then, with more than one problem, the same per row family pooled over
// all of them (the zoo's table: bench/zoo/README.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <sipline/sip.hpp>

using namespace sipline;
using namespace sipline::sip;

namespace {

struct Ratio {
  double value;
  std::string where;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

// Every ratio of every problem measured, by row family (the pooled table).
struct Pool {
  std::map<RowFamily, std::vector<Ratio>> ratios;
  std::map<RowFamily, int> problems;
};

void measure(const char* path, bool grid, Pool& pool);
void printPooled(const Pool& pool);

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || (std::strcmp(argv[1], "grid") != 0 && std::strcmp(argv[1], "certified") != 0)) {
    std::fprintf(stderr, "usage: %s grid|certified PROBLEM.yaml ...\n", argv[0]);
    return 2;
  }
  const bool grid = std::strcmp(argv[1], "grid") == 0;
  std::printf(
      "| problem | motion | family | rows x intervals | median | 95th pct | worst | worst row |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  Pool pool;
  for (int a = 2; a < argc; ++a) {
    try {
      measure(argv[a], grid, pool);
    } catch (const std::exception& e) {
      std::printf("| %s | – | – | – | – | – | – | failed: %s |\n", argv[a], e.what());
    }
  }
  if (argc > 3) printPooled(pool);
  return 0;
}

namespace {
void measure(const char* path, bool grid, Pool& pool) {
  {
    const Problem p = Problem::load(path);
    PlanOptions po = p.spec().plan;
    po.alm.threads = 2;
    if (grid) {
      po.method = EvaluationMethod::grid;
      po.grid_points = 20;
      po.certify = false;
    }
    const PlanResult plan_result = plan(p, po);
    EvaluateOptions taylor;
    taylor.taylor_order = builtTaylorOrders().back();
    taylor.threads = 2;
    const Evaluation enc = evaluate(p, plan_result.x, taylor);
    EvaluateOptions dense;
    dense.method = EvaluationMethod::grid;
    dense.grid_points = 400 * p.numIntervals() + 1;
    dense.threads = 2;
    const Evaluation samples = evaluate(p, plan_result.x, dense);
    std::map<RowFamily, std::vector<Ratio>> by_family;
    for (int i = 0; i < p.numIntervals(); ++i) {
      for (std::size_t r = 0; r < p.rows().size(); ++r) {
        if (!p.rowActive(static_cast<int>(r), i)) continue;
        const Interval& e = enc.enclosures[static_cast<std::size_t>(i)][r];
        const Interval& s = samples.enclosures[static_cast<std::size_t>(i)][r];
        const double ws = width(s), we = width(e);
        const Row& row = p.rows()[r];
        if (!std::isfinite(ws) || !std::isfinite(we) || !(ws * row.scale > 1e-9)) continue;
        by_family[rowTraits(row.type).family].push_back(
            {we / ws, row.name + " @" + std::to_string(i)});
      }
    }
    const std::string name = std::strrchr(path, '/') ? std::strrchr(path, '/') + 1 : path;
    for (const auto& [family, ratios] : by_family) {
      ++pool.problems[family];
      for (const Ratio& r : ratios) pool.ratios[family].push_back({r.value, name + ": " + r.where});
      std::vector<double> v;
      for (const Ratio& r : ratios) v.push_back(r.value);
      const auto worst =
          std::max_element(ratios.begin(), ratios.end(),
                           [](const Ratio& x, const Ratio& y) { return x.value < y.value; });
      std::printf("| %s | %s (%s) | %s | %zu | %.3g | %.3g | %.3g | %s |\n", name.c_str(),
                  grid ? "grid plan, 20 instants" : "certified plan", toString(plan_result.status),
                  toString(family), v.size(), quantile(v, 0.5), quantile(v, 0.95), worst->value,
                  worst->where.c_str());
    }
    std::fflush(stdout);
  }
}

void printPooled(const Pool& pool) {
  std::printf(
      "\n| family | problems | rows x intervals | median | 95th pct | worst | worst row |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& [family, ratios] : pool.ratios) {
    std::vector<double> v;
    for (const Ratio& r : ratios) v.push_back(r.value);
    const auto worst =
        std::max_element(ratios.begin(), ratios.end(),
                         [](const Ratio& x, const Ratio& y) { return x.value < y.value; });
    std::printf("| %s | %d | %zu | %.3g | %.3g | %.3g | %s |\n", toString(family),
                pool.problems.at(family), v.size(), quantile(v, 0.5), quantile(v, 0.95),
                worst->value, worst->where.c_str());
  }
}
}  // namespace

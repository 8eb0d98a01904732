#include "app/shaping/minimax_search.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <nlopt.hpp>

namespace rh1 {
namespace {

constexpr double kMarginBound = 10.0;  // the margins' own bound (lag::shapingMargins)

// NLopt asks for the objective and then each constraint at the same point, and COBYLA comes
// back to points it has been at with only t moved (its first simplex steps t at x0): one
// evaluation of each x serves them all
struct Evaluations {
  const std::function<std::vector<double>(const std::vector<double>&)>* margins;
  const std::function<bool()>* stop;
  nlopt::opt* opt;
  std::map<std::vector<double>, std::vector<double>> seen;
  const std::vector<double>* m = nullptr;  // at the latest point asked for

  void at(const std::vector<double>& xt) {
    std::vector<double> x(xt.begin(), xt.end() - 1);  // without t
    auto it = seen.find(x);
    if (it == seen.end()) {
      it = seen.emplace(std::move(x), (*margins)(std::vector<double>(xt.begin(), xt.end() - 1)))
               .first;
      if ((*stop)()) opt->force_stop();
    }
    m = &it->second;
  }
};

struct Constraint {
  Evaluations* evaluations;
  size_t k;
};

}  // namespace

void maximiseWorstMargin(const std::vector<double>& x0, const std::vector<double>& m0,
                         const MinimaxSearchOptions& options,
                         const std::function<std::vector<double>(const std::vector<double>&)>& margins,
                         const std::function<bool()>& stop) {
  if (x0.empty() || m0.empty() || options.max_evaluations < 1) return;
  const unsigned n = static_cast<unsigned>(x0.size());
  nlopt::opt opt(nlopt::LN_COBYLA, n + 1);
  std::vector<double> lo(n + 1, 0.0), hi(n + 1, 1.0);
  lo[n] = -kMarginBound;
  hi[n] = kMarginBound;
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);

  Evaluations evaluations{&margins, &stop, &opt, {{x0, m0}}};
  opt.set_max_objective(
      [](const std::vector<double>& xt, std::vector<double>&, void* data) {
        static_cast<Evaluations*>(data)->at(xt);
        return xt.back();
      },
      &evaluations);
  std::vector<Constraint> constraints;
  constraints.reserve(m0.size());
  for (size_t k = 0; k < m0.size(); ++k) constraints.push_back({&evaluations, k});
  for (Constraint& c : constraints)
    opt.add_inequality_constraint(
        [](const std::vector<double>& xt, std::vector<double>&, void* data) {
          const Constraint& c = *static_cast<Constraint*>(data);
          c.evaluations->at(xt);
          return xt.back() - (*c.evaluations->m)[c.k];  // t − margin_k <= 0
        },
        &c, 1e-6);
  opt.set_maxeval(options.max_evaluations);
  opt.set_stopval(options.stop_at);
  std::vector<double> step(n + 1, options.initial_step), xtol(n + 1, options.xtol);
  step[n] = 1.0;   // t: a tenth of the margins' range
  xtol[n] = 1e-3;
  opt.set_initial_step(step);
  opt.set_xtol_abs(xtol);

  std::vector<double> xt = x0;
  xt.push_back(std::clamp(*std::min_element(m0.begin(), m0.end()), -kMarginBound, kMarginBound));
  double t = 0.0;
  try {
    opt.optimize(xt, t);
  } catch (const std::exception&) {
    // a forced stop or NLopt's roundoff: the caller has kept its best all the same
  }
}

}  // namespace rh1

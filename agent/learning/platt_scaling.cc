#include "agent/learning/platt_scaling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace irl::agent::learning {
namespace {

double Sigmoid(double s) { return s >= 0 ? 1.0 / (1.0 + std::exp(-s)) : std::exp(s) / (1.0 + std::exp(s)); }

// log(1 + e^s) without overflow.
double Softplus(double s) { return s > 0 ? s + std::log1p(std::exp(-s)) : std::log1p(std::exp(s)); }

struct Problem {
  const std::vector<double>& z;
  std::vector<double> t;
  double prior;
  // -t log p - (1 - t) log (1 - p) = softplus(s) - t s, s = a z + b.
  double Loss(double a, double b) const {
    double l = 0.5 * prior * ((a - 1.0) * (a - 1.0) + b * b);
    for (std::size_t i = 0; i < z.size(); ++i) {
      const double s = a * z[i] + b;
      l += Softplus(s) - t[i] * s;
    }
    return l;
  }
};

}  // namespace

double PlattScaling::Tau(double logit) const { return Sigmoid(Score(logit)); }

PlattScaling FitPlatt(const std::vector<double>& logits, const std::vector<bool>& wrong, const PlattOptions& o) {
  if (logits.size() != wrong.size()) throw std::invalid_argument("FitPlatt: logits and labels differ in size");
  if (!(o.prior > 0) || !(o.min_slope > 0) || o.max_iterations < 1) throw std::invalid_argument("FitPlatt: bad options");
  for (double z : logits)
    if (!std::isfinite(z)) throw std::invalid_argument("FitPlatt: a logit is not finite");
  PlattScaling r;
  r.samples = static_cast<int>(logits.size());
  r.wrong = static_cast<int>(std::count(wrong.begin(), wrong.end(), true));
  if (logits.empty()) return r;
  const double n_pos = r.wrong, n_neg = r.samples - r.wrong;
  Problem p{logits, {}, o.prior};
  for (bool w : wrong) p.t.push_back(w ? (n_pos + 1.0) / (n_pos + 2.0) : 1.0 / (n_neg + 2.0));
  double a = 1.0, b = 0.0, loss = p.Loss(a, b);
  for (int it = 0; it < o.max_iterations; ++it) {
    double ga = o.prior * (a - 1.0), gb = o.prior * b, haa = o.prior, hab = 0.0, hbb = o.prior;
    for (std::size_t i = 0; i < logits.size(); ++i) {
      const double q = Sigmoid(a * logits[i] + b), d = q - p.t[i], w = q * (1.0 - q);
      ga += d * logits[i], gb += d;
      haa += w * logits[i] * logits[i], hab += w * logits[i], hbb += w;
    }
    const double det = haa * hbb - hab * hab;  // > 0: the prior makes the Hessian positive definite
    const double da = -(hbb * ga - hab * gb) / det, db = -(haa * gb - hab * ga) / det;
    double step = 1.0, na = a, nb = b, nl = loss;
    for (int k = 0; k < 40; ++k, step *= 0.5) {
      na = std::max(o.min_slope, a + step * da), nb = b + step * db;
      nl = p.Loss(na, nb);
      if (nl <= loss) break;
    }
    if (!(nl <= loss)) break;
    const bool done = std::abs(na - a) < 1e-12 && std::abs(nb - b) < 1e-12;
    a = na, b = nb, loss = nl;
    if (done || std::hypot(ga, gb) < 1e-10) break;
  }
  r.a = a, r.b = b;
  return r;
}

}  // namespace irl::agent::learning

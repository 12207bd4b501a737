#include "over_games.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace pg::reference {

Sample sampleOf(const std::vector<double>& values) {
  Sample s;
  double sum = 0;
  for (double v : values)
    if (!std::isnan(v)) {
      ++s.n;
      sum += v;
    }
  if (s.n == 0) {
    s.mean = s.low = s.high = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.mean = sum / s.n;
  double squares = 0;
  for (double v : values)
    if (!std::isnan(v)) squares += (v - s.mean) * (v - s.mean);
  s.low = s.high = s.mean;
  if (s.n < 2) return s;
  s.sd = std::sqrt(squares / (s.n - 1));
  const boost::math::students_t t(s.n - 1);
  const double half = boost::math::quantile(boost::math::complement(t, 0.025)) * s.sd / std::sqrt(s.n);
  s.low = s.mean - half;
  s.high = s.mean + half;
  return s;
}

WelchTest welch(const Sample& a, const Sample& b) {
  WelchTest w;
  if (a.n < 2 || b.n < 2) {
    w.p = std::numeric_limits<double>::quiet_NaN();
    return w;
  }
  const double va = a.sd * a.sd / a.n, vb = b.sd * b.sd / b.n;
  if (va + vb == 0) {
    w.p = a.mean == b.mean ? 1.0 : 0.0;
    w.t = a.mean == b.mean ? 0.0 : std::numeric_limits<double>::infinity();
    return w;
  }
  w.t = (a.mean - b.mean) / std::sqrt(va + vb);
  w.df = (va + vb) * (va + vb) / (va * va / (a.n - 1) + vb * vb / (b.n - 1));
  const boost::math::students_t dist(w.df);
  w.p = 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(w.t)));
  return w;
}

}  // namespace pg::reference

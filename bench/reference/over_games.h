#pragma once
// Statistics over games: each game is one sample of a figure. The 95 % interval of a mean is
// Student's t interval (n - 1 degrees of freedom); two series are compared by Welch's t test.
#include <vector>

namespace pg::reference {

struct Sample {
  int n = 0;
  double mean = 0, sd = 0;       // sd: the sample standard deviation (n - 1)
  double low = 0, high = 0;      // 95 % t interval of the mean (equal to the mean when n < 2)
};

Sample sampleOf(const std::vector<double>& values);  // NaN values are left out

struct WelchTest {
  double t = 0, df = 0, p = 1;  // two-sided p; p = 1 when both series are constant and equal
};

WelchTest welch(const Sample& a, const Sample& b);

}  // namespace pg::reference

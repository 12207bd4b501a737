#include "experiment/policies/policy_set.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "experiment/util/csv_text.h"
#include "experiment/util/files.h"
#include "learning/weights_store.h"

namespace pg::experiment {
namespace fs = std::filesystem;

bool PolicySpec::isRandom() const {
  if (from) return false;
  return !weights || std::all_of(weights->begin(), weights->end(), [](double w) { return w == 0.0; });
}

std::vector<PolicySpec> defaultPolicies() {
  std::vector<PolicySpec> set;
  for (const double sign : {1.0, -1.0})
    for (std::size_t j = 0; j < 5; ++j) {
      PolicyWeights w{};
      w[j] = sign;
      set.push_back({(sign > 0 ? "u" : "neg_u") + std::to_string(j + 1), w, std::nullopt});
    }
  set.push_back({"ones", PolicyWeights{1, 1, 1, 1, 1}, std::nullopt});
  set.push_back({kRandomPolicyName, PolicyWeights{}, std::nullopt});
  return set;
}

bool validPolicyName(const std::string& name) {
  if (name.empty() || name.size() > 40 || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char ch) {
    return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.' || ch == '+';
  });
}

PolicySpec parsePolicyOption(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--policy needs NAME=w1,w2,w3,w4,w5, got '" + text + "'");
  PolicySpec p;
  p.name = text.substr(0, eq);
  if (!validPolicyName(p.name))
    throw std::invalid_argument("--policy name '" + p.name + "' must be 1-40 letters, digits, '_', '-', '.' or '+'");
  const auto fields = splitCsv(std::string_view(text).substr(eq + 1));
  if (fields.size() != 5) throw std::invalid_argument("--policy " + p.name + " needs five weights w1,w2,w3,w4,w5");
  PolicyWeights w{};
  for (std::size_t j = 0; j < 5; ++j)
    if (!parseDouble(fields[j], w[j]) || !std::isfinite(w[j]))
      throw std::invalid_argument("--policy " + p.name + ": weight " + std::to_string(j + 1) + " is not a number");
  p.weights = w;
  return p;
}

PolicySpec parseFromOption(const std::string& text) {
  PolicySpec p;
  std::string path = text;
  // NAME=PATH only when the part before '=' is a valid name (a path may hold '=' too).
  if (const auto eq = text.find('='); eq != std::string::npos && validPolicyName(text.substr(0, eq))) {
    p.name = text.substr(0, eq);
    path = text.substr(eq + 1);
  }
  if (path.empty()) throw std::invalid_argument("--from needs a weights folder (RUN/checkpoints/N)");
  p.from = fs::absolute(path).lexically_normal();
  if (p.name.empty()) {
    fs::path folder = *p.from;
    if (folder.filename().empty()) folder = folder.parent_path();
    const fs::path parent = folder.parent_path();
    if (parent.filename() == "checkpoints" && !parent.parent_path().filename().empty())
      p.name = parent.parent_path().filename().string() + "-N" + folder.filename().string();
    else
      p.name = folder.filename().string();
    if (!validPolicyName(p.name))
      throw std::invalid_argument("--from " + text + ": give it a name, NAME=PATH (letters, digits, '_', '-', '.', '+')");
  }
  return p;
}

std::vector<PolicySpec> policySet(std::vector<PolicySpec> given, std::vector<PolicySpec> from) {
  std::vector<PolicySpec> set = given.empty() ? defaultPolicies() : std::move(given);
  for (auto& p : from) set.push_back(std::move(p));
  // The random-pass row is the baseline of every paired test: first, and always there.
  const auto random = std::find_if(set.begin(), set.end(), [](const PolicySpec& p) { return p.name == kRandomPolicyName; });
  if (random != set.end()) {
    if (!random->isRandom()) throw std::invalid_argument(std::string("the name '") + kRandomPolicyName +
                                                         "' is the random-pass row (w = 0); name the policy otherwise");
    set.erase(random);
  }
  set.insert(set.begin(), PolicySpec{kRandomPolicyName, PolicyWeights{}, std::nullopt});
  for (std::size_t i = 0; i < set.size(); ++i)
    for (std::size_t k = i + 1; k < set.size(); ++k)
      if (set[i].name == set[k].name) throw std::invalid_argument("two policies are called '" + set[i].name + "'");
  return set;
}

std::string describePolicy(const PolicySpec& policy) {
  if (policy.from) return "from " + policy.from->string();
  std::ostringstream text;
  text.precision(17);
  text << "w";
  const PolicyWeights w = policy.weights.value_or(PolicyWeights{});
  for (std::size_t j = 0; j < 5; ++j) text << (j == 0 ? " " : ",") << w[j];
  return text.str();
}

void writePolicyWeights(const fs::path& dir, const PolicyWeights& w) {
  fs::create_directories(dir);
  for (int unum = 2; unum <= 11; ++unum) {
    learning::WeightsRecord record;
    record.unum = unum;
    std::copy(w.begin(), w.end(), record.weights.begin());
    // A file that already holds w is left alone: the cluster tasks of one policy start at once and
    // all call this, and two writers renaming the same temporary file would fail.
    const fs::path file = learning::weightsPath(dir, unum);
    if (fs::exists(file) && readTextFile(file) == learning::formatWeights(record)) continue;
    learning::saveWeights(file, record);
  }
}

std::optional<PolicyWeights> meanWeightsOf(const fs::path& dir) {
  PolicyWeights sum{};
  int files = 0;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    int unum = 0;
    if (std::sscanf(name.c_str(), "midfielder_%d.weights", &unum) != 1 ||
        name != "midfielder_" + std::to_string(unum) + ".weights")
      continue;
    try {
      const auto record = learning::loadWeights(entry.path(), unum);
      if (!record) continue;
      for (std::size_t j = 0; j < 5; ++j) sum[j] += record->weights[j];
      ++files;
    } catch (const learning::WeightsFileError&) {
      continue;  // the evaluation itself reports a malformed file
    }
  }
  if (files == 0) return std::nullopt;
  for (double& w : sum) w /= files;
  return sum;
}

}  // namespace pg::experiment

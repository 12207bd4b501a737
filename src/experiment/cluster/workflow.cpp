#include "experiment/cluster/workflow.h"

namespace pg::experiment {

const WorkflowJob* Workflow::find(const std::string& key) const {
  for (const auto& job : jobs)
    if (job.key == key) return &job;
  return nullptr;
}

std::string arraySpec(const std::vector<int>& ids) {
  std::string spec;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    if (!spec.empty()) spec += ',';
    spec += std::to_string(ids[i]);
    if (j > i) spec += '-' + std::to_string(ids[j]);
    i = j + 1;
  }
  return spec;
}

}  // namespace pg::experiment

#include "discoverage/study/stages.hpp"

#include <cassert>

namespace dc {

UnemploymentStretch longestUnemployment(std::span<const IterationMetrics> metrics,
                                        int before_iteration) {
  UnemploymentStretch best;
  const int end = std::min(before_iteration, static_cast<int>(metrics.size()));
  int first = -1;
  for (int k = 0; k < end; ++k) {
    const bool unemployed = metrics[static_cast<std::size_t>(k)].unemployed_robots > 0;
    if (unemployed && first < 0) first = k;
    if (!unemployed && first >= 0) {
      const UnemploymentStretch s{first, k - 1};
      if (s.length() > best.length()) best = s;
      first = -1;
    }
  }
  return best;
}

std::vector<Stage> pickStages(std::span<const IterationMetrics> metrics,
                              std::span<const RobotState> trajectory, int robot_count,
                              int completed_at) {
  assert(!metrics.empty() && robot_count > 0);
  assert(trajectory.size() == metrics.size() * static_cast<std::size_t>(robot_count));
  const int last = static_cast<int>(metrics.size()) - 1;
  std::vector<std::pair<StageKind, int>> wanted{{StageKind::Initial, 0}};
  const UnemploymentStretch s =
      longestUnemployment(metrics, completed_at >= 0 ? completed_at : last + 1);
  if (s.first >= 0) {
    wanted.emplace_back(StageKind::UnemployedBegins, s.first);
    wanted.emplace_back(StageKind::UnemployedEnds, s.last + 1);
  }
  if (completed_at >= 0 && completed_at <= last)
    wanted.emplace_back(StageKind::ExplorationDone, completed_at);
  wanted.emplace_back(StageKind::Final, last);

  std::vector<Stage> stages;
  for (const auto& [kind, iteration] : wanted) {
    if (!stages.empty() && stages.back().iteration >= iteration) {
      // The end of the run wins over completion when they coincide: it is the more specific name
      // of the picture people look for.
      if (kind == StageKind::Final && stages.back().kind == StageKind::ExplorationDone)
        stages.back().kind = kind;
      continue;
    }
    Stage st{kind, iteration, {}};
    for (int r = 0; r < robot_count; ++r)
      if (trajectory[static_cast<std::size_t>(iteration) * robot_count + r].mode !=
          RobotMode::Explore)
        st.unemployed.push_back(r);
    stages.push_back(std::move(st));
  }
  return stages;
}

std::string stageCaption(const Stage& stage) {
  std::string text = "iteration " + std::to_string(stage.iteration);
  if (stage.kind == StageKind::Initial) return text + ": start";
  if (stage.kind == StageKind::ExplorationDone) text += ": exploration complete";
  if (stage.kind == StageKind::Final) text += ": final coverage configuration";
  if (stage.kind == StageKind::ExplorationDone || stage.kind == StageKind::Final) return text;
  if (stage.unemployed.empty()) return text + ": every robot exploring again";
  text += ": robot";
  if (stage.unemployed.size() > 1) text += "s";
  for (std::size_t i = 0; i < stage.unemployed.size(); ++i)
    text += (i == 0                             ? " "
             : i + 1 == stage.unemployed.size() ? " and "
                                                : ", ") +
            std::to_string(stage.unemployed[i] + 1);
  return text + " unemployed";
}

}  // namespace dc

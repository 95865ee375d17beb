#include "raster/frame_graph.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace duo::raster {

std::vector<bool> FrameGraph::kept(const std::vector<std::string>& outputs) const {
  std::set<std::string> needed(outputs.begin(), outputs.end());
  std::vector<bool> keep(passes_.size(), false);
  for (std::size_t i = passes_.size(); i-- > 0;) {
    const Pass& p = passes_[i];
    keep[i] = std::any_of(p.writes.begin(), p.writes.end(), [&](const std::string& w) { return needed.count(w) > 0; });
    if (keep[i]) needed.insert(p.reads.begin(), p.reads.end());
  }
  // Every read of a kept pass is written before it, if it is written at all
  // (a writer after its reader would be culled above, silently).
  std::set<std::string> written_before;
  for (std::size_t i = 0; i < passes_.size(); ++i) {
    if (!keep[i]) continue;
    for (const std::string& r : passes_[i].reads) {
      if (written_before.count(r)) continue;
      for (std::size_t j = i + 1; j < passes_.size(); ++j)
        if (std::count(passes_[j].writes.begin(), passes_[j].writes.end(), r))
          throw std::logic_error("frame graph: pass '" + passes_[i].name + "' reads '" + r + "' before pass '" +
                                 passes_[j].name + "' writes it");
    }
    written_before.insert(passes_[i].writes.begin(), passes_[i].writes.end());
  }
  return keep;
}

std::vector<std::string> FrameGraph::plan(const std::vector<std::string>& outputs) const {
  const std::vector<bool> keep = kept(outputs);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < passes_.size(); ++i)
    if (keep[i]) names.push_back(passes_[i].name);
  return names;
}

std::vector<std::string> FrameGraph::execute(const std::vector<std::string>& outputs) {
  const std::vector<bool> keep = kept(outputs);
  std::vector<std::string> ran;
  for (std::size_t i = 0; i < passes_.size(); ++i) {
    if (!keep[i]) continue;
    passes_[i].run();
    ran.push_back(passes_[i].name);
  }
  return ran;
}

}  // namespace duo::raster

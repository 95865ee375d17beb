#pragma once
// A frame as a small graph (after Filament's FrameGraph): each pass declares
// the resources it reads and writes, by name. plan() keeps only the passes
// that contribute to the frame's outputs, walking back from them (a pass
// whose outputs nothing reads does not run), in the order they were added;
// a resource must be written before it is read. The resources themselves
// live in the frame's own state: a name here is the passes' contract.
#include <functional>
#include <string>
#include <vector>

namespace duo::raster {

class FrameGraph {
 public:
  struct Pass {
    std::string name;
    std::vector<std::string> reads, writes;
    std::function<void()> run;
  };

  void add(Pass pass) { passes_.push_back(std::move(pass)); }

  // The names of the passes that contribute to `outputs`, in order. Throws
  // std::logic_error for a pass that reads a resource a later pass writes
  // (one no pass writes is the frame's input).
  std::vector<std::string> plan(const std::vector<std::string>& outputs) const;
  // Runs the planned passes; returns their names.
  std::vector<std::string> execute(const std::vector<std::string>& outputs);

 private:
  std::vector<bool> kept(const std::vector<std::string>& outputs) const;
  std::vector<Pass> passes_;
};

}  // namespace duo::raster

// progress.h: how long work (a render, a reference, a sweep) reports how far it got. The
// libraries never draw anything: the CLI's progress bar implements this interface.
#pragma once

#include <string>

namespace bvhsim::render {

class Progress {
  public:
    virtual ~Progress() = default;
    /// What the units reported next belong to ("loft reference", a run's name).
    virtual void set_label(std::string label) = 0;
    /// `done` of `total` units are finished.
    virtual void update(double done, double total) = 0;
};

/// Progress nobody watches.
class NoProgress final : public Progress {
  public:
    void set_label(std::string) override {}
    void update(double, double) override {}
};

}  // namespace bvhsim::render

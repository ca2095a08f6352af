// progress_bar.h: a progress bar on stderr for work over a couple of seconds (docs/cli.md),
// drawn only when stderr is a terminal, so logs and pipes stay clean.
#pragma once

#include <chrono>
#include <string>

#include "bvhsim/render/progress.h"

namespace bvhsim::cli {

class ProgressBar final : public render::Progress {
  public:
    explicit ProgressBar(std::string label);
    ~ProgressBar() override;
    /// Reports `done` of `total`; draws once two seconds have passed, at most 10 times a second.
    void update(double done, double total) override;
    void set_label(std::string label) override { m_label = std::move(label); }

  private:
    std::string m_label;
    bool m_enabled;
    bool m_drawn = false;
    std::chrono::steady_clock::time_point m_start, m_last_draw;
};

}  // namespace bvhsim::cli

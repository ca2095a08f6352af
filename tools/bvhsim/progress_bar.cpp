#include "progress_bar.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace bvhsim::cli {

ProgressBar::ProgressBar(std::string label)
    : m_label(std::move(label)),
      m_enabled(::isatty(STDERR_FILENO) != 0),
      m_start(std::chrono::steady_clock::now()),
      m_last_draw(m_start) {}

ProgressBar::~ProgressBar() {
    if (m_drawn) std::fprintf(stderr, "\r\033[K");
}

void ProgressBar::update(double done, double total) {
    if (!m_enabled) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    if (elapsed < 2.0 || std::chrono::duration<double>(now - m_last_draw).count() < 0.1) return;
    m_last_draw = now;
    m_drawn = true;
    const double fraction = total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
    const int width = 30, filled = static_cast<int>(fraction * width);
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r\033[K%s [%.*s%*s] %3.0f%%  %.0fs left", m_label.c_str(), filled,
                 "==============================", width - filled, "", 100.0 * fraction, eta);
    std::fflush(stderr);
}

}  // namespace bvhsim::cli

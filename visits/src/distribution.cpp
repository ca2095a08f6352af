#include "bvhsim/visits/distribution.h"

#include <algorithm>
#include <cmath>

namespace bvhsim::visits {

double percentile(const std::vector<double>& sorted, double p) {
    if (sorted.empty()) return 0.0;
    const auto rank = static_cast<size_t>(std::ceil(p * static_cast<double>(sorted.size())));
    return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}

nlohmann::ordered_json distribution_json(std::vector<double>& values) {
    values.erase(
        std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
        values.end());
    nlohmann::ordered_json out;
    out["count"] = values.size();
    if (values.empty()) {
        for (const char* key : {"mean", "min", "p10", "p50", "p90", "p99", "max"})
            out[key] = nullptr;
        return out;
    }
    std::sort(values.begin(), values.end());
    double sum = 0.0;
    for (double v : values) sum += v;  // in sorted order: the same bits every run
    out["mean"] = sum / static_cast<double>(values.size());
    out["min"] = values.front();
    out["p10"] = percentile(values, 0.10);
    out["p50"] = percentile(values, 0.50);
    out["p90"] = percentile(values, 0.90);
    out["p99"] = percentile(values, 0.99);
    out["max"] = values.back();
    return out;
}

}  // namespace bvhsim::visits

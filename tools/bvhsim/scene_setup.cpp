#include "scene_setup.h"

#include <charconv>

#include "cli_args.h"

namespace bvhsim::cli {

std::vector<float> parse_number_list(const std::string& text, const std::string& option) {
    std::vector<float> values;
    for (const std::string& item : split_list(text)) {
        float value = 0;
        auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
        if (item.empty() || error != std::errc() || end != item.data() + item.size() ||
            !std::isfinite(value))
            throw UsageError("--" + option + " expects numbers separated by commas, got '" + text +
                             "'");
        values.push_back(value);
    }
    if (values.empty()) throw UsageError("--" + option + " is empty");
    return values;
}

}  // namespace bvhsim::cli

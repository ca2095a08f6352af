#include "sweep_column_readers.h"

#include <utility>

namespace bvhsim::study::column_readers {

Json lookup(const Json& root, std::string_view path) {
    const Json* node = &root;
    while (!path.empty()) {
        const size_t slash = path.find('/');
        const std::string key(path.substr(0, slash));
        if (!node->is_object()) return nullptr;
        const auto found = node->find(key);
        if (found == node->end()) return nullptr;
        node = &*found;
        path = slash == std::string_view::npos ? std::string_view() : path.substr(slash + 1);
    }
    return *node;
}

Json ratio_or_null(const Json& num, const Json& den) {
    if (!num.is_number() || !den.is_number() || !(den.get<double>() > 0.0)) return nullptr;
    return num.get<double>() / den.get<double>();
}

Reader at(std::string path) {
    return [path = std::move(path)](const RowSource& source) { return lookup(source.stats, path); };
}

Reader at_or(std::string path, std::string fallback) {
    return [path = std::move(path), fallback = std::move(fallback)](const RowSource& source) {
        Json value = lookup(source.stats, path);
        return value.is_null() ? Json(fallback) : value;
    };
}

Reader ratio(std::string num, std::string den) {
    return [num = std::move(num), den = std::move(den)](const RowSource& source) {
        return ratio_or_null(lookup(source.stats, num), lookup(source.stats, den));
    };
}

namespace {

bool is_ao(const RowSource& source) {
    return lookup(source.stats, "settings/mode") == "ao";
}

}  // namespace

Reader ao_only(Reader read) {
    return [read = std::move(read)](const RowSource& source) {
        return is_ao(source) ? read(source) : Json(nullptr);
    };
}

Reader pt_only(Reader read) {
    return [read = std::move(read)](const RowSource& source) {
        return is_ao(source) ? Json(nullptr) : read(source);
    };
}

}  // namespace bvhsim::study::column_readers

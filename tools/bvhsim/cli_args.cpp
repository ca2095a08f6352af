#include "cli_args.h"

#include <charconv>
#include <cstdio>
#include <sstream>

namespace bvhsim::cli {

OptionParser::OptionParser(std::string command, std::string synopsis)
    : m_command(std::move(command)), m_synopsis(std::move(synopsis)) {}

OptionParser& OptionParser::value(std::string name, std::string metavar, std::string help,
                                  std::string default_value) {
    m_specs.push_back(
        {std::move(name), std::move(metavar), std::move(help), std::move(default_value), false});
    return *this;
}

OptionParser& OptionParser::flag(std::string name, std::string help) {
    m_specs.push_back({std::move(name), "", std::move(help), "", true});
    return *this;
}

OptionParser& OptionParser::deprecated_alias(std::string old_name, const std::string& name) {
    Spec alias = spec(name);
    alias.help = "deprecated: the old name of --" + name;
    alias.default_value.clear();
    alias.name = std::move(old_name);
    alias.alias_of = name;
    m_specs.push_back(std::move(alias));
    return *this;
}

const OptionParser::Spec& OptionParser::spec(const std::string& name) const {
    for (const auto& s : m_specs)
        if (s.name == name) return s;
    throw UsageError("unknown option --" + name + " (see bvhsim " + m_command + " --help)");
}

bool OptionParser::parse(Args args) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (arg == "--help" || arg == "-h") {
            std::fputs(help().c_str(), stdout);
            return false;
        }
        if (arg.size() < 3 || arg.substr(0, 2) != "--")
            throw UsageError("unexpected argument '" + std::string(arg) + "' (see bvhsim " +
                             m_command + " --help)");
        std::string name(arg.substr(2));
        std::string inline_value;
        const bool has_inline = name.find('=') != std::string::npos;
        if (has_inline) {
            inline_value = name.substr(name.find('=') + 1);
            name = name.substr(0, name.find('='));
        }
        const Spec& s = spec(name);
        if (!s.alias_of.empty()) name = s.alias_of;
        const auto given = m_spelling.try_emplace(name, s.name).first->second;
        if (given != s.name)
            throw UsageError("--" + given + " and --" + s.name + " are the same option: give one");
        if (s.is_flag) {
            if (has_inline) throw UsageError("--" + s.name + " takes no value");
            m_values[name] = "1";
        } else if (has_inline) {
            m_values[name] = inline_value;
        } else {
            if (i + 1 >= args.size()) throw UsageError("--" + s.name + " needs a value");
            m_values[name] = std::string(args[++i]);
        }
    }
    return true;
}

bool OptionParser::declares(const std::string& name) const {
    for (const auto& s : m_specs)
        if (s.name == name) return true;
    return false;
}

std::vector<std::string> OptionParser::names() const {
    std::vector<std::string> out;
    for (const auto& s : m_specs) out.push_back(s.name);
    return out;
}

bool OptionParser::has(const std::string& name) const {
    spec(name);
    return m_values.count(name) != 0;
}

std::string OptionParser::get(const std::string& name) const {
    const Spec& s = spec(name);
    auto it = m_values.find(name);
    return it != m_values.end() ? it->second : s.default_value;
}

double OptionParser::get_double(const std::string& name) const {
    const std::string text = get(name);
    double value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
        throw UsageError("--" + name + " expects a number, got '" + text + "'");
    return value;
}

long long OptionParser::get_int(const std::string& name) const {
    const std::string text = get(name);
    long long value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
        throw UsageError("--" + name + " expects an integer, got '" + text + "'");
    return value;
}

long long OptionParser::get_int_in(const std::string& name, long long low, long long high) const {
    const long long value = get_int(name);
    if (value < low || value > high)
        throw UsageError("--" + name + " must be in " + std::to_string(low) + ".." +
                         std::to_string(high));
    return value;
}

std::vector<std::string> OptionParser::get_list(const std::string& name) const {
    const std::string text = get(name);
    const std::vector<std::string> items = split_list(text);
    for (const auto& item : items)
        if (item.empty()) throw UsageError("--" + name + " has an empty item: '" + text + "'");
    if (items.empty()) throw UsageError("--" + name + " is empty");
    return items;
}

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, ',');) items.push_back(item);
    return items;
}

std::string OptionParser::help() const {
    std::ostringstream out;
    out << "usage: bvhsim " << m_command << " " << m_synopsis << "\n\noptions:\n";
    for (const auto& s : m_specs) {
        std::string left = "--" + s.name + (s.is_flag ? "" : " " + s.metavar);
        out << "  " << left << std::string(left.size() < 24 ? 24 - left.size() : 1, ' ') << s.help;
        if (!s.default_value.empty()) out << " (default " << s.default_value << ")";
        out << "\n";
    }
    out << "  --help                  this text\n";
    return out.str();
}

}  // namespace bvhsim::cli

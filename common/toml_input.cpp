#include "common/toml_input.h"

#include "common/text_encoding.h"

#include <toml.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace trackbed {

struct TomlTable::Document {
    std::string fileName;
    toml::value root;
};
struct TomlTable::Node {
    const toml::value* value; // points into Document::root (kept alive by doc_)
};

bool Range::contains(double x) const {
    if (!std::isfinite(x)) return false;
    if (minOpen ? !(x > min) : !(x >= min)) return false;
    if (maxOpen ? !(x < max) : !(x <= max)) return false;
    return true;
}

std::string Range::describe() const {
    const bool hasMin = min > -1e307;
    const bool hasMax = max < 1e307;
    std::ostringstream out;
    if (!hasMin && !hasMax) return "a finite number";
    if (hasMin && !hasMax) {
        out << "a number " << (minOpen ? "> " : ">= ") << formatValue(min);
    } else if (!hasMin) {
        out << "a number " << (maxOpen ? "< " : "<= ") << formatValue(max);
    } else {
        out << "a number in " << (minOpen ? '(' : '[') << formatValue(min) << ", "
            << formatValue(max) << (maxOpen ? ')' : ']');
    }
    return out.str();
}

TomlTable::TomlTable(std::shared_ptr<Document> doc, std::shared_ptr<const Node> node,
                     std::string path)
    : doc_(std::move(doc)), node_(std::move(node)), path_(std::move(path)),
      read_(std::make_shared<std::set<std::string>>()) {}

namespace {

// toml11 3.7 parses nested arrays and inline tables by recursion without a depth limit: a
// file of a few thousand '[' overflows the stack (found by fuzz_irregularity_spec; about
// 1100 levels under AddressSanitizer). Real inputs nest two or three levels, so brackets and
// braces outside strings and comments are counted first and deep nesting is refused.
// The same pass refuses empty arrays, which toml11 also mishandles (see below).
void requireSafeForToml11(const std::string& text, const std::string& name) {
    constexpr int kMaxDepth = 64;
    int line = 1, column = 1, depth = 0;
    size_t i = 0;
    // Advances over one byte, keeping the line and column of the message.
    auto step = [&] {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
        ++i;
    };
    auto startsWith = [&](const char* s) { return text.compare(i, std::char_traits<char>::length(s), s) == 0; };
    while (i < text.size()) {
        const char c = text[i];
        if (c == '#') {
            while (i < text.size() && text[i] != '\n') step();
        } else if (startsWith("\"\"\"") || startsWith("'''")) {
            // Multi-line string (TOML 1.0 "String"): basic ones have backslash escapes.
            const bool basic = c == '"';
            const char* close = basic ? "\"\"\"" : "'''";
            for (int k = 0; k < 3; ++k) step();
            while (i < text.size() && !startsWith(close)) {
                if (basic && text[i] == '\\' && i + 1 < text.size()) step();
                step();
            }
            for (int k = 0; k < 3 && i < text.size(); ++k) step();
        } else if (c == '"' || c == '\'') {
            // One-line string: ends at its quote or, if unterminated, at the end of the line.
            step();
            while (i < text.size() && text[i] != c && text[i] != '\n') {
                if (c == '"' && text[i] == '\\' && i + 1 < text.size() && text[i + 1] != '\n') step();
                step();
            }
            if (i < text.size() && text[i] == c) step();
        } else {
            if (c == '[') {
                // toml11 3.7 takes back() of an empty array when a later dotted key or table
                // header goes through its key (`a = []` then `a.b = 1`): undefined behaviour,
                // found by fuzz_irregularity_spec. No input of trackbed needs an empty array.
                size_t j = i + 1;
                while (j < text.size()) {
                    if (text[j] == '#') {
                        while (j < text.size() && text[j] != '\n') ++j;
                    } else if (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n') {
                        ++j;
                    } else {
                        break;
                    }
                }
                if (j < text.size() && text[j] == ']') {
                    throw InputError(InputLocation{name, line, ""}, "[] (an empty array) at column " + std::to_string(column),
                                     "an array with at least one element");
                }
            }
            if (c == '[' || c == '{') {
                if (++depth > kMaxDepth) {
                    throw InputError(InputLocation{name, line, ""},
                                     "arrays or inline tables nested deeper than " + std::to_string(kMaxDepth) +
                                         " levels at column " + std::to_string(column),
                                     "at most " + std::to_string(kMaxDepth) + " levels of nesting");
                }
            } else if ((c == ']' || c == '}') && depth > 0) {
                --depth;
            }
            step();
        }
    }
}

} // namespace

TomlTable TomlTable::parseFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseString(text.str(), path);
}

TomlTable TomlTable::parseString(const std::string& text, const std::string& name) {
    checkUtf8Text(text, name); // toml11 3.7 reads past its buffer on some invalid UTF-8
    requireSafeForToml11(text, name);
    auto doc = std::make_shared<Document>();
    doc->fileName = name;
    std::istringstream in(text);
    try {
        doc->root = toml::parse(in, name);
    } catch (const toml::syntax_error& e) {
        throw InputError(name + ": TOML syntax error:\n" + e.what());
    } catch (const std::exception& e) {
        throw InputError(name + ": not a readable TOML file: " + e.what());
    }
    if (!doc->root.is_table()) throw InputError(name + ": expected a TOML table at top level");
    auto node = std::make_shared<Node>(Node{&doc->root});
    return TomlTable(doc, node, "");
}

const std::string& TomlTable::fileName() const { return doc_->fileName; }

std::string TomlTable::dotted(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

const void* TomlTable::lookup(const std::string& key) const {
    const auto& table = node_->value->as_table();
    auto it = table.find(key);
    if (it == table.end()) return nullptr;
    read_->insert(key);
    return &it->second;
}

InputLocation TomlTable::locationOf(const std::string& key) const {
    InputLocation where{doc_->fileName, 0, dotted(key)};
    const auto& table = node_->value->as_table();
    auto it = table.find(key);
    if (it != table.end()) {
        where.line = static_cast<int>(it->second.location().line());
    } else {
        where.line = static_cast<int>(node_->value->location().line());
    }
    return where;
}

void TomlTable::fail(const std::string& key, const std::string& value,
                     const std::string& expected) const {
    throw InputError(locationOf(key), value, expected);
}

const void* TomlTable::require(const std::string& key) const {
    const void* v = lookup(key);
    if (!v) fail(key, "(missing)", "this key to be present");
    return v;
}

bool TomlTable::has(const std::string& key) const {
    return node_->value->as_table().count(key) != 0;
}

namespace {
const toml::value& as(const void* p) { return *static_cast<const toml::value*>(p); }
// The value as a message shows it. Tables and arrays holding tables or arrays are only
// named: toml11's serializer formats a nested value again at every level (time doubling
// per level: a 60-byte file of 24 dotted-key levels over a multi-line string took minutes;
// found by fuzz_irregularity_spec). A long value is cut at a character boundary.
std::string show(const toml::value& v) {
    if (v.is_table()) return "(a table)";
    if (v.is_array())
        for (const auto& e : v.as_array())
            if (e.is_table() || e.is_array())
                return "(a nested array of " + std::to_string(v.as_array().size()) + " elements)";
    std::ostringstream out;
    out << v;
    std::string s = out.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    constexpr std::size_t kMaxShown = 80;
    if (s.size() > kMaxShown) {
        std::size_t cut = kMaxShown;
        while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut; // UTF-8 continuation byte
        s = s.substr(0, cut) + "... (" + std::to_string(s.size()) + " characters)";
    }
    return s;
}
} // namespace

double TomlTable::number(const std::string& key, const Range& range) {
    const toml::value& v = as(require(key));
    double x = 0;
    if (v.is_floating()) x = v.as_floating();
    else if (v.is_integer()) x = static_cast<double>(v.as_integer());
    else fail(key, show(v), "a number");
    if (!range.contains(x)) fail(key, show(v), range.describe());
    return x;
}

double TomlTable::number(const std::string& key, double fallback, const Range& range) {
    if (!has(key)) return fallback;
    return number(key, range);
}

long TomlTable::integer(const std::string& key, long lo, long hi) {
    const toml::value& v = as(require(key));
    if (!v.is_integer()) fail(key, show(v), "an integer");
    long x = static_cast<long>(v.as_integer());
    if (x < lo || x > hi) {
        fail(key, show(v), "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return x;
}

long TomlTable::integer(const std::string& key, long fallback, long lo, long hi) {
    if (!has(key)) return fallback;
    return integer(key, lo, hi);
}

bool TomlTable::boolean(const std::string& key) {
    const toml::value& v = as(require(key));
    if (!v.is_boolean()) fail(key, show(v), "true or false");
    return v.as_boolean();
}

bool TomlTable::boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    return boolean(key);
}

std::string TomlTable::string(const std::string& key) {
    const toml::value& v = as(require(key));
    if (!v.is_string()) fail(key, show(v), "a string");
    return v.as_string().str;
}

std::string TomlTable::string(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    return string(key);
}

std::string TomlTable::choice(const std::string& key, const std::vector<std::string>& allowed) {
    std::string s = string(key);
    for (const auto& a : allowed)
        if (a == s) return s;
    std::string list;
    for (size_t i = 0; i < allowed.size(); ++i) list += (i ? ", " : "") + ("\"" + allowed[i] + "\"");
    fail(key, "\"" + s + "\"", "one of " + list);
}

std::string TomlTable::choice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
    if (!has(key)) return fallback;
    return choice(key, allowed);
}

std::vector<double> TomlTable::numbers(const std::string& key, const Range& range) {
    const toml::value& v = as(require(key));
    if (!v.is_array()) fail(key, show(v), "an array of numbers");
    std::vector<double> out;
    for (const auto& e : v.as_array()) {
        double x = 0;
        if (e.is_floating()) x = e.as_floating();
        else if (e.is_integer()) x = static_cast<double>(e.as_integer());
        else fail(key, show(e), "an array of numbers");
        if (!range.contains(x)) fail(key, show(e), "every element " + range.describe());
        out.push_back(x);
    }
    return out;
}

std::vector<std::string> TomlTable::strings(const std::string& key) {
    const toml::value& v = as(require(key));
    if (!v.is_array()) fail(key, show(v), "an array of strings");
    std::vector<std::string> out;
    for (const auto& e : v.as_array()) {
        if (!e.is_string()) fail(key, show(e), "an array of strings");
        out.push_back(e.as_string().str);
    }
    return out;
}

TomlTable TomlTable::table(const std::string& key) {
    const toml::value& v = as(require(key));
    if (!v.is_table()) fail(key, show(v), "a table [" + dotted(key) + "]");
    return TomlTable(doc_, std::make_shared<Node>(Node{&v}), dotted(key));
}

std::optional<TomlTable> TomlTable::optionalTable(const std::string& key) {
    if (!has(key)) return std::nullopt;
    return table(key);
}

std::vector<TomlTable> TomlTable::tables(const std::string& key) {
    const toml::value& v = as(require(key));
    if (!v.is_array()) fail(key, show(v), "an array of tables [[" + dotted(key) + "]]");
    std::vector<TomlTable> out;
    size_t i = 0;
    for (const auto& e : v.as_array()) {
        if (!e.is_table()) fail(key, show(e), "an array of tables [[" + dotted(key) + "]]");
        out.push_back(TomlTable(doc_, std::make_shared<Node>(Node{&e}),
                                dotted(key) + "[" + std::to_string(i++) + "]"));
    }
    return out;
}

void TomlTable::finish() const {
    for (const auto& kv : node_->value->as_table()) {
        if (!read_->count(kv.first)) {
            throw InputError(locationOf(kv.first), "(unknown key)",
                             "no key '" + kv.first + "' here; check its spelling");
        }
    }
}

} // namespace trackbed

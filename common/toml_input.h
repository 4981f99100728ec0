// TomlTable: a checked reader for the project's TOML input files (track descriptions,
// scenario parameter files, profiles' metadata). Every getter validates the value, and
// finish() rejects keys that were never read, so a typo is an error and not a silent default.
// All failures throw InputError naming the file, the line, the dotted key and the value.
//
// Ownership: a TomlTable shares the parsed document; copies are cheap and independent in
// what they have read.
#pragma once

#include "common/input_error.h"

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace trackbed {

/// An interval a number must lie in; describe() is what the error message expects.
struct Range {
    double min = -1e308;
    double max = 1e308;
    bool minOpen = false; ///< true: min itself is not allowed
    bool maxOpen = false;

    static Range any() { return {}; }
    static Range positive() { return {0.0, 1e308, true, false}; }
    static Range nonNegative() { return {0.0, 1e308, false, false}; }
    static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
    /// [lo, hi): used for Poisson's ratio, for example [0, 0.5).
    static Range halfOpen(double lo, double hi) { return {lo, hi, false, true}; }
    bool contains(double x) const;
    std::string describe() const;
};

class TomlTable {
public:
    /// Parses a file; a syntax error becomes an InputError with the library's line and column.
    static TomlTable parseFile(const std::string& path);
    /// Parses text; `name` stands for the file in messages.
    static TomlTable parseString(const std::string& text, const std::string& name);

    bool has(const std::string& key) const;

    double number(const std::string& key, const Range& range = Range::any());
    double number(const std::string& key, double fallback, const Range& range);
    long integer(const std::string& key, long lo, long hi);
    long integer(const std::string& key, long fallback, long lo, long hi);
    bool boolean(const std::string& key);
    bool boolean(const std::string& key, bool fallback);
    std::string string(const std::string& key);
    std::string string(const std::string& key, const std::string& fallback);
    /// A string that must be one of `allowed`.
    std::string choice(const std::string& key, const std::vector<std::string>& allowed);
    std::string choice(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& allowed);
    std::vector<double> numbers(const std::string& key, const Range& range = Range::any());
    std::vector<std::string> strings(const std::string& key);

    TomlTable table(const std::string& key);
    std::optional<TomlTable> optionalTable(const std::string& key);
    /// An array of tables ([[key]] in TOML).
    std::vector<TomlTable> tables(const std::string& key);

    /// Throws InputError for the first key of this table that no getter has read.
    /// Call it after reading a table (sub-tables call their own finish()).
    void finish() const;

    /// File, line and dotted key of `key` in this table (line 0 if absent).
    InputLocation locationOf(const std::string& key) const;
    const std::string& fileName() const;
    /// Dotted path of this table from the root ("" for the root).
    const std::string& path() const { return path_; }

    /// Throws an InputError about `key` with the given value text and expectation.
    [[noreturn]] void fail(const std::string& key, const std::string& value,
                           const std::string& expected) const;

private:
    struct Document;
    struct Node;
    TomlTable(std::shared_ptr<Document> doc, std::shared_ptr<const Node> node, std::string path);
    const void* lookup(const std::string& key) const; // returns const toml::value* or nullptr
    const void* require(const std::string& key) const;
    std::string dotted(const std::string& key) const;

    std::shared_ptr<Document> doc_;
    std::shared_ptr<const Node> node_;
    std::string path_;
    std::shared_ptr<std::set<std::string>> read_;
};

} // namespace trackbed

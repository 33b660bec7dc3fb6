#pragma once
// Reading a TOML scenario with a memory of which keys were asked for, so that unknown keys are
// errors, and every error names the file, the line, the key and the allowed range.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "scenario/units.h"
#include "vec2.h"

namespace oh {

class Section {
public:
    Section(const toml::table* table, std::string path, std::shared_ptr<const std::string> file,
            toml::source_region where);

    bool has(const char* key) const;
    /// A quantity with a unit, in SI. lo/hi are SI bounds, inclusive; `allowed` says them to a
    /// person ("> 0 mm", "[0, 90) deg").
    double quantity(const char* key, Dim d, double def, double lo, double hi, const char* allowed);
    double number(const char* key, double def, double lo, double hi, const char* allowed);
    int64_t integer(const char* key, int64_t def, int64_t lo, int64_t hi);
    bool flag(const char* key, bool def);
    std::string choice(const char* key, const std::string& def, const std::vector<std::string>& allowed);
    std::string text(const char* key, const std::string& def);
    /// ["200 mm", "0 mm"]
    Vec2 point(const char* key, const Vec2& def);
    std::vector<double> quantities(const char* key, Dim d, double lo, double hi, const char* allowed);
    std::vector<double> numbers(const char* key, double lo, double hi, const char* allowed);

    /// A sub-table; an absent one reads as empty (all defaults).
    Section section(const char* key);
    /// An array of tables ([[procedure.events]]).
    std::vector<Section> sections(const char* key);

    /// Fails on any key that nobody asked for, listing the known ones.
    void finish() const;

    [[noreturn]] void fail(const char* key, const std::string& message) const;
    const std::string& path() const { return path_; }

private:
    const toml::node* node(const char* key);
    std::string where(const toml::node* n) const;
    std::string fullKey(const char* key) const;

    const toml::table* table_;
    std::string path_;
    std::shared_ptr<const std::string> file_;
    toml::source_region region_;
    std::set<std::string> asked_;
};

} // namespace oh

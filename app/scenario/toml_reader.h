#pragma once
// Reading a TOML scenario with a memory of which keys were asked for, so that unknown keys are
// errors, and every error names the file, the line, the key and the allowed range.
#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "scenario/choices.h"
#include "scenario/units.h"
#include "vec2.h"

namespace oh {

/// Where each key was written: "file:line", or "file (--set)". A scenario merges base files and
/// overrides into one table, so the place is recorded per dotted key as they are read.
struct Origins {
    std::string file;                          ///< the scenario given on the command line
    std::map<std::string, std::string> where;  ///< "particles.count" -> "base.toml:12"
    /// Keys a base file gave that do not apply with this file's choices: the reader passes over
    /// them, and the scenario as run (the run folder's copy) leaves them out.
    mutable std::set<std::string> ignored;

    /// Records every key of `t` (from `file`) under `prefix`, replacing earlier records.
    void record(const toml::table& t, const std::string& prefix, const std::string& from);
    /// Records `key` and everything under it as coming from --set.
    void recordOverride(const std::string& key, const toml::node& value);
    /// Whether a recorded place ("FILE:LINE" or "FILE (--set)") is a --set.
    static bool isSetPlace(const std::string& place);

    static constexpr const char* kSetSuffix = " (--set)";
};

class Section {
public:
    Section(const toml::table* table, std::string path, std::shared_ptr<const Origins> origins);

    bool has(const char* key) const;
    /// A quantity with a unit, in SI. lo/hi are SI bounds, inclusive; `allowed` says them to a
    /// person ("> 0 mm", "[0, 90) deg").
    double quantity(const char* key, Dim d, double def, double lo, double hi, const char* allowed);
    double number(const char* key, double def, double lo, double hi, const char* allowed);
    int64_t integer(const char* key, int64_t def, int64_t lo, int64_t hi);
    bool flag(const char* key, bool def);
    std::string choice(const char* key, const std::string& def, const std::vector<std::string>& allowed);
    /// A choice read as its enum (app/scenario/choices.h names the values).
    template <class E> E choiceOf(const char* key, E def)
    {
        const auto& names = ChoiceNames<E>::names;
        const std::vector<std::string> allowed(names.begin(), names.end());
        const std::string v = choice(key, nameOf(def), allowed);
        return E(std::find(allowed.begin(), allowed.end(), v) - allowed.begin());
    }
    std::string text(const char* key, const std::string& def);
    /// ["200 mm", "0 mm"]
    Vec2 point(const char* key, const Vec2& def);
    /// [["x mm", "y mm"], ...]; empty when absent.
    std::vector<Vec2> points(const char* key);
    /// ["a", "b", ...]; empty when absent.
    std::vector<std::string> texts(const char* key);
    std::vector<double> quantities(const char* key, Dim d, double lo, double hi, const char* allowed);
    std::vector<double> numbers(const char* key, double lo, double hi, const char* allowed);

    /// A sub-table; an absent one reads as empty (all defaults).
    Section section(const char* key);
    /// An array of tables ([[procedure.events]]).
    std::vector<Section> sections(const char* key);
    /// The names of the keys in this table (sorted), each marked as asked for: the caller reads
    /// every one (named sub-tables such as [materials.steel]).
    std::vector<std::string> keys();

    /// `key` is valid in this table, but only `when` (e.g. "shape = \"polygon\""), which does not
    /// hold here: finish() says so, rather than "unknown key". `choice` (may be null): the key of
    /// this table that decides it; a --set of that choice passes over the file's own `key`, as a
    /// base file's is passed over (a command line can change a choice, but not delete a key).
    void onlyWhen(const char* key, const std::string& when, const char* choice = nullptr);
    /// Whether the key came from a base file (not the scenario given, nor --set).
    bool inherited(const std::string& name) const;
    /// Whether the key came from --set.
    bool overridden(const std::string& name) const;

    /// Fails on any key that nobody asked for, listing the known ones (and the nearest, as
    /// "did you mean"), or saying in which context it would be valid.
    void finish() const;

    /// Throws the InputError for `key`. When a key not asked for is a near miss of an absent one
    /// that was (`radius_mn` for `radius_min`), the typo is named first: it is the likely cause.
    [[noreturn]] void fail(const char* key, const std::string& message) const;
    /// "file:line" where this table was written.
    std::string location() const { return where(path_); }
    const std::string& path() const { return path_; }

private:
    const toml::node* node(const char* key);
    std::string where(const std::string& full_key) const;
    std::string fullKey(const char* key) const;

    const toml::table* table_;
    std::string path_;
    std::shared_ptr<const Origins> origins_;
    /// The first key not asked for, and the asked key it nearly spells ("" when none is near);
    /// with near_absent_only, the first that nearly spells an asked key absent from the table.
    std::pair<std::string, std::string> firstUnknown(bool near_absent_only) const;
    std::string unknownKeyMessage(const std::string& name, const std::string& near) const;

    std::set<std::string> asked_;
    struct OnlyWhen {
        std::string when;   ///< the context in which the key is valid
        std::string choice; ///< the key of this table that decides it ("" if none is named)
    };
    std::map<std::string, OnlyWhen> only_when_;
};

} // namespace oh

#include "scenario/toml_reader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <algorithm>
#include <vector>

#include "errors.h"

namespace oh {
namespace {

/// The first unit of the list, for examples in messages.
std::string unitsFirst(Dim d)
{
    const std::string list = unitList(d);
    return list.substr(0, list.find(','));
}

/// Edits (insert, delete, replace, swap two neighbours) from a to b, capped at 3: enough to tell a
/// typo from another word.
int editDistance(const std::string& a, const std::string& b)
{
    const size_t n = a.size(), m = b.size();
    if (n > m + 3 || m > n + 3) return 3;
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
    for (size_t i = 0; i <= n; ++i) d[i][0] = int(i);
    for (size_t j = 0; j <= m; ++j) d[0][j] = int(j);
    for (size_t i = 1; i <= n; ++i)
        for (size_t j = 1; j <= m; ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return std::min(d[n][m], 3);
}

} // namespace

void Origins::record(const toml::table& t, const std::string& prefix, const std::string& from)
{
    for (const auto& [k, v] : t) {
        const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        where[key] = fmt::format("{}:{}", from, v.source().begin.line);
        if (const toml::table* sub = v.as_table()) record(*sub, key, from);
        if (const toml::array* a = v.as_array())
            for (size_t i = 0; i < a->size(); ++i)
                if (const toml::table* e = (*a)[i].as_table()) {
                    where[fmt::format("{}[{}]", key, i)] = fmt::format("{}:{}", from, (*a)[i].source().begin.line);
                    record(*e, fmt::format("{}[{}]", key, i), from);
                }
    }
}

void Origins::recordOverride(const std::string& key, const toml::node& value)
{
    // Drop what the files said under this key, then mark it and its children as --set.
    for (auto it = where.lower_bound(key); it != where.end() && it->first.compare(0, key.size(), key) == 0;)
        it = where.erase(it);
    where[key] = file + kSetSuffix;
    toml::table wrapper;
    wrapper.insert("v", value);
    Origins sub;
    sub.record(wrapper, "", "");
    for (const auto& [k, v] : sub.where)
        if (k.size() > 1) where[key + k.substr(1)] = file + kSetSuffix;
}

bool Origins::isSetPlace(const std::string& place)
{
    const std::string suffix = kSetSuffix;
    return place.size() >= suffix.size() && place.compare(place.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Section::Section(const toml::table* table, std::string path, std::shared_ptr<const Origins> origins)
    : table_(table), path_(std::move(path)), origins_(std::move(origins))
{
}

std::string Section::fullKey(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

std::string Section::where(const std::string& full_key) const
{
    // The key itself, else the nearest enclosing table that was written somewhere.
    for (std::string k = full_key; !k.empty(); k = k.substr(0, k.find_last_of(".[") == std::string::npos ? 0 : k.find_last_of(".["))) {
        const auto it = origins_->where.find(k);
        if (it != origins_->where.end()) return it->second;
    }
    return origins_->file;
}

void Section::fail(const char* key, const std::string& message) const
{
    const std::string error = fmt::format("{}: {}: {}", where(fullKey(key)), fullKey(key), message);
    const auto [typo, near] = firstUnknown(true);
    if (!typo.empty())
        throw InputError(fmt::format("{}; because of it {} kept its default, and then: {}", unknownKeyMessage(typo, near),
                                     fullKey(near.c_str()), error));
    throw InputError(error);
}

const toml::node* Section::node(const char* key)
{
    asked_.insert(key);
    return table_ ? table_->get(key) : nullptr;
}

bool Section::has(const char* key) const { return table_ && table_->get(key); }

double Section::quantity(const char* key, Dim d, double def, double lo, double hi, const char* allowed)
{
    const toml::node* n = node(key);
    if (!n) return def;
    const auto s = n->value<std::string>();
    if (!s) {
        if (n->is_number())
            fail(key, fmt::format("missing unit: write {} as a string with its unit, e.g. \"{} {}\" "
                                  "(units: {})", n->value<double>().value_or(0), n->value<double>().value_or(0),
                                  unitsFirst(d), unitList(d)));
        fail(key, fmt::format("expected a quantity with a unit as a string (units: {})", unitList(d)));
    }
    double si = 0;
    std::string err;
    if (!parseQuantity(*s, d, si, err)) fail(key, err);
    if (!(si >= lo && si <= hi)) fail(key, fmt::format("\"{}\" is out of range (allowed: {})", *s, allowed));
    return si;
}

double Section::number(const char* key, double def, double lo, double hi, const char* allowed)
{
    const toml::node* n = node(key);
    if (!n) return def;
    if (n->is_string()) fail(key, fmt::format("expected a plain number, got the string \"{}\" (this value has no unit)",
                                              *n->value<std::string>()));
    if (!n->is_number()) fail(key, "expected a number");
    const double v = *n->value<double>();
    if (!(v >= lo && v <= hi)) fail(key, fmt::format("{} is out of range (allowed: {})", v, allowed));
    return v;
}

int64_t Section::integer(const char* key, int64_t def, int64_t lo, int64_t hi)
{
    const toml::node* n = node(key);
    if (!n) return def;
    if (!n->is_integer()) fail(key, "expected an integer");
    const int64_t v = *n->value<int64_t>();
    if (v < lo || v > hi) fail(key, fmt::format("{} is out of range (allowed: {} to {})", v, lo, hi));
    return v;
}

bool Section::flag(const char* key, bool def)
{
    const toml::node* n = node(key);
    if (!n) return def;
    if (!n->is_boolean()) fail(key, "expected true or false");
    return *n->value<bool>();
}

std::string Section::text(const char* key, const std::string& def)
{
    const toml::node* n = node(key);
    if (!n) return def;
    if (!n->is_string()) fail(key, "expected a string");
    return *n->value<std::string>();
}

std::string Section::choice(const char* key, const std::string& def, const std::vector<std::string>& allowed)
{
    const std::string v = text(key, def);
    for (const std::string& a : allowed)
        if (a == v) return v;
    fail(key, fmt::format("unknown value \"{}\" (allowed: {})", v, fmt::join(allowed, ", ")));
}

namespace {

/// ["x mm", "y mm"] in SI; false with `err` set when it is not such a pair.
bool parsePoint(const toml::node& n, Vec2& p, std::string& err)
{
    const toml::array* a = n.as_array();
    err = "expected a point [\"x mm\", \"y mm\"]";
    if (!a || a->size() != 2) return false;
    for (int k = 0; k < 2; ++k) {
        const auto s = (*a)[k].value<std::string>();
        if (!s) {
            err += " with units";
            return false;
        }
        if (!parseQuantity(*s, Dim::length, p[k], err)) return false;
    }
    return true;
}

} // namespace

Vec2 Section::point(const char* key, const Vec2& def)
{
    const toml::node* n = node(key);
    if (!n) return def;
    Vec2 p;
    std::string err;
    if (!parsePoint(*n, p, err)) fail(key, err);
    return p;
}

std::vector<Vec2> Section::points(const char* key)
{
    std::vector<Vec2> out;
    const toml::node* n = node(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected a list of points [[\"x mm\", \"y mm\"], ...]");
    for (size_t k = 0; k < a->size(); ++k) {
        Vec2 p;
        std::string err;
        if (!parsePoint(*a->get(k), p, err)) fail(key, fmt::format("point {}: {}", k, err));
        out.push_back(p);
    }
    return out;
}

std::vector<std::string> Section::texts(const char* key)
{
    std::vector<std::string> out;
    const toml::node* n = node(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected a list of strings");
    for (const toml::node& e : *a) {
        const auto s = e.value<std::string>();
        if (!s) fail(key, "expected a list of strings");
        out.push_back(*s);
    }
    return out;
}

std::vector<double> Section::quantities(const char* key, Dim d, double lo, double hi, const char* allowed)
{
    std::vector<double> out;
    const toml::node* n = node(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, fmt::format("expected an array of quantities such as [\"3 mm\", \"4 mm\"] (units: {})", unitList(d)));
    for (const toml::node& e : *a) {
        const auto s = e.value<std::string>();
        double si = 0;
        std::string err;
        if (!s) fail(key, fmt::format("every entry needs a unit (units: {})", unitList(d)));
        if (!parseQuantity(*s, d, si, err)) fail(key, err);
        if (!(si >= lo && si <= hi)) fail(key, fmt::format("\"{}\" is out of range (allowed: {})", *s, allowed));
        out.push_back(si);
    }
    return out;
}

std::vector<double> Section::numbers(const char* key, double lo, double hi, const char* allowed)
{
    std::vector<double> out;
    const toml::node* n = node(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of numbers");
    for (const toml::node& e : *a) {
        if (!e.is_number()) fail(key, "expected an array of numbers");
        const double v = *e.value<double>();
        if (!(v >= lo && v <= hi)) fail(key, fmt::format("{} is out of range (allowed: {})", v, allowed));
        out.push_back(v);
    }
    return out;
}

Section Section::section(const char* key)
{
    const toml::node* n = node(key);
    if (n && !n->is_table()) fail(key, "expected a table");
    return Section(n ? n->as_table() : nullptr, fullKey(key), origins_);
}

std::vector<Section> Section::sections(const char* key)
{
    std::vector<Section> out;
    const toml::node* n = node(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a || (!a->empty() && !a->is_array_of_tables())) fail(key, fmt::format("expected an array of tables ([[{}]])", fullKey(key)));
    for (size_t k = 0; k < a->size(); ++k)
        out.emplace_back((*a)[k].as_table(), fmt::format("{}[{}]", fullKey(key), k), origins_);
    return out;
}

std::vector<std::string> Section::keys()
{
    std::vector<std::string> out;
    if (!table_) return out;
    for (const auto& [k, v] : *table_) out.emplace_back(k.str());
    asked_.insert(out.begin(), out.end());
    return out;
}

void Section::onlyWhen(const char* key, const std::string& when, const char* choice)
{
    only_when_[key] = OnlyWhen{when, choice ? choice : ""};
}

bool Section::overridden(const std::string& name) const { return Origins::isSetPlace(where(fullKey(name.c_str()))); }

bool Section::inherited(const std::string& name) const
{
    // Keys of the file itself read "FILE:LINE", --set ones "FILE (--set)".
    const std::string w = where(fullKey(name.c_str())), &file = origins_->file;
    return !(w.rfind(file, 0) == 0 && (w.size() == file.size() || w[file.size()] == ':' || w[file.size()] == ' '));
}

std::pair<std::string, std::string> Section::firstUnknown(bool near_absent_only) const
{
    if (!table_) return {};
    for (const auto& [k, v] : *table_) {
        const std::string name(k.str());
        if (asked_.count(name)) continue;
        // A key a base file gave that does not apply with this file's choices is the base's
        // business; so is the file's own key that a --set of its choice made moot.
        const auto when = only_when_.find(name);
        const bool passed_over = when != only_when_.end() &&
                                 (inherited(name) || (!when->second.choice.empty() && overridden(when->second.choice) && !overridden(name)));
        if (!near_absent_only && passed_over) {
            origins_->ignored.insert(fullKey(name.c_str()));
            continue;
        }
        std::string near;
        for (const std::string& a : asked_) {
            const int d = editDistance(name, a);
            if ((!near_absent_only || !table_->get(a)) && d <= (a.size() > 4 ? 2 : 1) && (near.empty() || d < editDistance(name, near)))
                near = a;
        }
        if (!near_absent_only || (!near.empty() && !only_when_.count(name))) return {name, near};
    }
    return {};
}

std::string Section::unknownKeyMessage(const std::string& name, const std::string& near) const
{
    const std::string head = fmt::format("{}: {}", where(fullKey(name.c_str())), fullKey(name.c_str()));
    const auto when = only_when_.find(name);
    if (when != only_when_.end()) return fmt::format("{}: valid only with {}", head, when->second.when);
    if (!near.empty()) return fmt::format("{}: unknown key (did you mean {}?)", head, near);
    return fmt::format("{}: unknown key (known keys here: {})", head, fmt::join(asked_, ", "));
}

void Section::finish() const
{
    const auto [name, near] = firstUnknown(false);
    if (!name.empty()) throw InputError(unknownKeyMessage(name, near));
}

} // namespace oh

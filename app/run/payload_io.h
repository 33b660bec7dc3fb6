#pragma once
// The raw-bytes payloads of checkpoint.bin and fill_state.bin: plain structs and strings written
// as they are; the reader checks every count against the bytes left, so a short file is refused.
#include <cstdint>
#include <fmt/format.h>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "errors.h"
#include "run/cargo_shape.h"

namespace oh {

template <class T>
void putRaw(std::ostream& out, const T& v)
{
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

inline void putString(std::ostream& out, const std::string& s)
{
    putRaw(out, uint64_t(s.size()));
    out.write(s.data(), std::streamsize(s.size()));
}

/// A list of plain structs: its count, then each as it is.
template <class T>
void putRecords(std::ostream& out, const std::vector<T>& v)
{
    putRaw(out, uint64_t(v.size()));
    for (const T& x : v) putRaw(out, x);
}

struct PayloadReader {
    std::istringstream in;
    const std::string& source;
    size_t size;

    template <class T>
    T get()
    {
        T v{};
        if (!in.read(reinterpret_cast<char*>(&v), sizeof v)) throw truncated();
        return v;
    }
    std::string getString()
    {
        const uint64_t n = get<uint64_t>();
        if (n > left()) throw truncated();
        std::string s(n, '\0');
        in.read(s.data(), std::streamsize(n));
        return s;
    }
    /// A list putRecords wrote.
    template <class T>
    std::vector<T> getRecords()
    {
        const uint64_t n = get<uint64_t>();
        if (n > left() / sizeof(T)) throw truncated();
        std::vector<T> v(n);
        for (T& x : v) x = get<T>();
        return v;
    }
    size_t left() { return size - size_t(in.tellg()); }
    InputError truncated() const { return InputError(fmt::format("{}: data ends early", source)); }
};

/// The surface profile taken when the fill settled (both files carry it).
inline void putProfile(std::ostream& out, const SurfaceProfile& p)
{
    putRaw(out, p.x0_m), putRaw(out, p.bin_m), putRaw(out, uint64_t(p.top_m.size()));
    out.write(reinterpret_cast<const char*>(p.top_m.data()), std::streamsize(p.top_m.size() * sizeof(double)));
}

inline SurfaceProfile getProfile(PayloadReader& r)
{
    SurfaceProfile p;
    p.x0_m = r.get<double>(), p.bin_m = r.get<double>();
    const uint64_t bins = r.get<uint64_t>();
    if (bins > r.left() / sizeof(double)) throw r.truncated();
    p.top_m.resize(bins);
    for (double& v : p.top_m) v = r.get<double>();
    return p;
}

} // namespace oh

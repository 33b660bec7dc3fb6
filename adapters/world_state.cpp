#include "world_state.h"

#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <istream>
#include <optional>
#include <ostream>

#include "errors.h"

namespace oh {
namespace {

constexpr char kMagic[16] = "orehold-state-4";  // 4: 56-byte contacts (wall contacts alone keep normal and point), no m_lim

template <class T>
void put(std::ostream& out, const T& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); }

template <class T>
void putArray(std::ostream& out, const std::vector<T>& v)
{
    put(out, uint64_t(v.size()));
    out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}

struct Reader {
    std::istream& in;
    const std::string& source;
    uint64_t end; ///< stream position of the last byte + 1: no count may promise more than is there
    uint64_t left() { return end - uint64_t(in.tellg()); }
    template <class T>
    T get()
    {
        T v;
        if (!in.read(reinterpret_cast<char*>(&v), sizeof v))
            throw InputError(fmt::format("{}: truncated state file", source));
        return v;
    }
    /// An array of the saved length, which must be expect_size where one is given.
    template <class T>
    void getArray(std::vector<T>& v, std::optional<uint64_t> expect_size, const char* what)
    {
        const uint64_t n = get<uint64_t>();
        if (expect_size && n != *expect_size)
            throw InputError(fmt::format("{}: {} has {} entries, expected {}", source, what, n, *expect_size));
        if (n > left() / sizeof(T)) throw InputError(fmt::format("{}: truncated in {} ({} entries)", source, what, n));
        v.resize(n);
        if (!in.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T))))
            throw InputError(fmt::format("{}: truncated in {}", source, what));
    }
};

/// What the World assumes of its particles; a state breaking it is refused, not loaded.
void checkParticles(const Particles& p, const std::string& source)
{
    const auto bad = [&](size_t i, const char* what) {
        return InputError(fmt::format("{}: particle {}: {} out of range", source, i, what));
    };
    for (size_t i = 0; i < p.size(); ++i) {
        if (!(p.pos[i].allFinite() && p.vel[i].allFinite() && p.force[i].allFinite())) throw bad(i, "position, velocity or force");
        if (!(std::isfinite(p.angle[i]) && std::isfinite(p.omega[i]) && std::isfinite(p.torque[i])))
            throw bad(i, "angle, spin or torque");
        if (!(p.radius[i] > 0 && p.mass[i] > 0 && p.inertia[i] > 0) || !std::isfinite(p.radius[i] + p.mass[i] + p.inertia[i]))
            throw bad(i, "radius, mass or inertia");
        if (p.shape[i] < -1 || p.shape[i] >= int32_t(p.shapes.size())) throw bad(i, "shape index");
    }
    for (const PolygonShape& s : p.shapes) {
        bool finite = std::isfinite(s.bounding_radius);
        for (const Vec2& v : s.v) finite = finite && v.allFinite();
        if (s.count < 3 || s.count > kMaxPolygonVertices || !finite)
            throw InputError(fmt::format("{}: polygon with {} vertices or a non-finite one", source, s.count));
    }
}

/// A saved contact's flags and point count are raw bytes: anything but 0/1 (found by fuzzing) is
/// refused before it is read as a bool.
void checkContact(const Contact& c, const std::string& source)
{
    const auto byte = [](const bool& b) { return *reinterpret_cast<const unsigned char*>(&b); };
    if (byte(c.touching) > 1 || byte(c.sliding) > 1 || c.points > 2 || !std::isfinite(c.xi[0] + c.xi[1]))
        throw InputError(fmt::format("{}: contact ({}, {}): corrupt flags or spring", source, c.i, c.j));
}

} // namespace

void writeWorldState(std::ostream& out, const World& w)
{
    out.write(kMagic, sizeof kMagic);
    put(out, w.time());
    put(out, w.stepCount());
    const Particles& p = w.particles();
    put(out, uint64_t(p.size()));
    putArray(out, p.pos), putArray(out, p.vel), putArray(out, p.force), putArray(out, p.angle);
    putArray(out, p.omega), putArray(out, p.torque), putArray(out, p.radius), putArray(out, p.mass);
    putArray(out, p.inertia), putArray(out, p.locked), putArray(out, p.contact_count);
    putArray(out, p.shape), putArray(out, p.shapes), putArray(out, p.material);
    putArray(out, w.contacts().particle);
    putArray(out, w.contacts().wall);
    put(out, w.energyBalance());
}

namespace {

/// The magic and the time, checked: the stream is then at the step count.
double readHead(Reader& r)
{
    char magic[sizeof kMagic];
    if (!r.in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
        throw InputError(fmt::format("{}: not an orehold state file (or another version)", r.source));
    const double t = r.get<double>();
    if (!(t >= 0 && t <= kMaxStateTimeS))
        throw InputError(fmt::format("{}: state time {} s out of range (allowed: 0 to {:g} s)", r.source, t, kMaxStateTimeS));
    return t;
}

Reader readerAt(std::istream& in, const std::string& source)
{
    const auto here = in.tellg();
    in.seekg(0, std::ios::end);
    Reader r{in, source, uint64_t(in.tellg())};
    in.seekg(here);
    return r;
}

} // namespace

double peekStateTime(std::istream& in, const std::string& source)
{
    const auto here = in.tellg();
    Reader r = readerAt(in, source);
    const double t = readHead(r);
    in.seekg(here);
    return t;
}

void readWorldState(std::istream& in, World& w, const std::string& source)
{
    Reader r = readerAt(in, source);
    const double t = readHead(r);
    const int64_t step = r.get<int64_t>();
    if (step < 0) throw InputError(fmt::format("{}: step count {} out of range (allowed: 0 and up)", source, step));
    const uint64_t n = r.get<uint64_t>();
    // As a World is made (and a run stops before its sink takes the last one): at least one particle,
    // and no more than bytes left. Found by fuzzing: 0, and UINT64_MAX, which getArray once took
    // for "any size", brought the time step's check to the lightest of none.
    if (n == 0 || n > r.left())
        throw InputError(fmt::format("{}: particle count {} out of range (allowed: 1 to the {} bytes left)", source, n, r.left()));
    Particles p;
    r.getArray(p.pos, n, "pos"), r.getArray(p.vel, n, "vel"), r.getArray(p.force, n, "force");
    r.getArray(p.angle, n, "angle"), r.getArray(p.omega, n, "omega"), r.getArray(p.torque, n, "torque");
    r.getArray(p.radius, n, "radius"), r.getArray(p.mass, n, "mass"), r.getArray(p.inertia, n, "inertia");
    r.getArray(p.locked, n, "locked");
    r.getArray(p.contact_count, n, "contact_count");
    r.getArray(p.shape, n, "shape");
    r.getArray(p.shapes, std::nullopt, "shapes");
    r.getArray(p.material, n, "material");
    checkParticles(p, source);
    std::vector<Contact> pc;
    std::vector<WallContact> wc;
    r.getArray(pc, std::nullopt, "particle contacts");
    r.getArray(wc, std::nullopt, "wall contacts");
    for (const Contact& c : pc)
        if (c.i < 0 || uint64_t(c.i) >= n || c.j < 0 || uint64_t(c.j) >= n)
            throw InputError(fmt::format("{}: contact with a particle out of range", source));
    for (const WallContact& c : wc)
        if (c.i < 0 || uint64_t(c.i) >= n || c.j < 0 || size_t(c.j) >= w.walls().size())
            throw InputError(fmt::format("{}: wall contact out of range (scenario changed?)", source));
    for (const Contact& c : pc) checkContact(c, source);
    for (const WallContact& c : wc) checkContact(c, source);
    const EnergyBalance energy = r.get<EnergyBalance>();
    const double* terms = reinterpret_cast<const double*>(&energy);
    for (size_t k = 0; k < sizeof energy / sizeof(double); ++k)
        if (!std::isfinite(terms[k])) throw InputError(fmt::format("{}: energy balance not finite", source));
    try {
        w.restore(t, step, std::move(p), pc, wc);
        w.setEnergyBalance(energy);
    } catch (const SimulationError& e) { // e.g. a saved contact the broadphase does not find
        throw InputError(fmt::format("{}: {}", source, e.what()));
    }
}

} // namespace oh

#include "vtk_writer.h"

#include <cstdint>
#include <fmt/format.h>
#include <iterator>

namespace oh {

namespace {

void pieceBegin(std::string& s, size_t points, size_t verts, size_t lines, size_t polys = 0)
{
    fmt::format_to(std::back_inserter(s),
                   "<?xml version=\"1.0\"?>\n"
                   "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                   "  <PolyData>\n"
                   "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\""
                   " NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                   points, verts, lines, polys);
}

void pieceEnd(std::string& s) { s += "    </Piece>\n  </PolyData>\n</VTKFile>\n"; }

/// A <DataArray> of n tuples; value(k, c) is component c of tuple k. name may be null (Points).
/// Doubles print with fmt's shortest form that reads back exactly.
template <class Value>
void dataArray(std::string& s, const char* type, const char* name, int components, size_t n,
               Value&& value)
{
    auto out = std::back_inserter(s);
    fmt::format_to(out, "        <DataArray type=\"{}\"", type);
    if (name) fmt::format_to(out, " Name=\"{}\"", name);
    fmt::format_to(out, " NumberOfComponents=\"{}\" format=\"ascii\">\n", components);
    for (size_t k = 0; k < n; ++k) {
        for (int c = 0; c < components; ++c) fmt::format_to(out, c ? " {}" : "{}", value(k, c));
        s += '\n';
    }
    s += "        </DataArray>\n";
}

/// A 2D vector as a 3-component tuple (VTK's vectors are 3D).
double component(const Vec2& v, int c) { return c < 2 ? v[c] : 0.0; }

void points(std::string& s, size_t n, const std::vector<Vec2>& p)
{
    s += "      <Points>\n";
    dataArray(s, "Float64", nullptr, 3, n, [&](size_t k, int c) { return component(p[k], c); });
    s += "      </Points>\n";
}

/// <Verts> or <Lines>: n cells of `size` consecutive points each.
void cells(std::string& s, const char* tag, size_t n, int size)
{
    fmt::format_to(std::back_inserter(s), "      <{}>\n", tag);
    dataArray(s, "Int64", "connectivity", 1, n * size, [](size_t k, int) { return int64_t(k); });
    dataArray(s, "Int64", "offsets", 1, n, [&](size_t k, int) { return int64_t((k + 1) * size); });
    fmt::format_to(std::back_inserter(s), "      </{}>\n", tag);
}

/// <Polys>: cell k takes the next size[k] points, in order.
void polys(std::string& s, const std::vector<int>& size)
{
    std::vector<int64_t> offset;
    int64_t end = 0;
    for (int m : size) offset.push_back(end += m);
    s += "      <Polys>\n";
    dataArray(s, "Int64", "connectivity", 1, size_t(end), [](size_t k, int) { return int64_t(k); });
    dataArray(s, "Int64", "offsets", 1, offset.size(), [&](size_t k, int) { return offset[k]; });
    s += "      </Polys>\n";
}

std::string xmlAttribute(const std::string& text)
{
    std::string out;
    for (char ch : text) {
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += ch;
        }
    }
    return out;
}

} // namespace

std::string particlesVtp(const World& w)
{
    const Particles& p = w.particles();
    const size_t n = p.size();
    std::string s;
    pieceBegin(s, n, n, 0);
    s += "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    dataArray(s, "Float64", "radius", 1, n, [&](size_t k, int) { return p.radius[k]; });
    dataArray(s, "Float64", "velocity", 3, n, [&](size_t k, int c) { return component(p.vel[k], c); });
    dataArray(s, "Float64", "omega", 1, n, [&](size_t k, int) { return p.omega[k]; });
    dataArray(s, "Int32", "contact_count", 1, n, [&](size_t k, int) { return int(p.contact_count[k]); });
    dataArray(s, "Float64", "force", 3, n, [&](size_t k, int c) { return component(p.force[k], c); });
    dataArray(s, "Int32", "locked", 1, n, [&](size_t k, int) { return int(p.locked[k]); });
    dataArray(s, "Float64", "angle", 1, n, [&](size_t k, int) { return p.angle[k]; });
    dataArray(s, "Int32", "is_polygon", 1, n, [&](size_t k, int) { return int(!p.isDisc(k)); });
    s += "      </PointData>\n";
    points(s, n, p.pos);
    cells(s, "Verts", n, 1);
    pieceEnd(s);
    return s;
}

std::string polygonsVtp(const World& w)
{
    const Particles& p = w.particles();
    std::vector<Vec2> corner;  // every polygon's vertices, polygon after polygon
    std::vector<int> size;     // vertices per polygon
    std::vector<size_t> index; // particle per polygon
    for (size_t i = 0; i < p.size(); ++i) {
        if (p.isDisc(i)) continue;
        const int count = p.shapes[p.shape[i]].count;
        for (int k = 0; k < count; ++k) corner.push_back(p.vertex(i, k));
        size.push_back(count);
        index.push_back(i);
    }
    const size_t n = index.size();
    std::string s;
    pieceBegin(s, corner.size(), 0, 0, n);
    s += "      <CellData Scalars=\"speed\">\n";
    dataArray(s, "Int32", "particle_id", 1, n, [&](size_t k, int) { return int(index[k]); });
    dataArray(s, "Float64", "speed", 1, n, [&](size_t k, int) { return p.vel[index[k]].norm(); });
    dataArray(s, "Int32", "contact_count", 1, n,
              [&](size_t k, int) { return int(p.contact_count[index[k]]); });
    s += "      </CellData>\n";
    points(s, corner.size(), corner);
    polys(s, size);
    pieceEnd(s);
    return s;
}

std::string contactsVtp(const World& w)
{
    const Particles& p = w.particles();
    std::vector<Vec2> ends;               // two per line
    std::vector<const Contact*> contact;  // one per line
    for (const Contact& c : w.contacts().particle) {
        if (!c.touching) continue;
        ends.push_back(p.pos[c.i]);
        ends.push_back(p.pos[c.j]);
        contact.push_back(&c);
    }
    for (const WallContact& c : w.contacts().wall) {
        if (!c.touching) continue;
        ends.push_back(p.pos[c.i]);
        ends.push_back(c.point);
        contact.push_back(&c);
    }
    const size_t n = contact.size();
    std::string s;
    pieceBegin(s, 2 * n, 0, n);
    s += "      <CellData Scalars=\"normal_force\">\n";
    dataArray(s, "Float64", "normal_force", 1, n, [&](size_t k, int) { return contact[k]->f_n; });
    dataArray(s, "Float64", "tangential_force", 1, n, [&](size_t k, int) { return contact[k]->f_t; });
    dataArray(s, "Int32", "sliding", 1, n, [&](size_t k, int) { return int(contact[k]->sliding); });
    s += "      </CellData>\n";
    points(s, 2 * n, ends);
    cells(s, "Lines", n, 2);
    pieceEnd(s);
    return s;
}

std::string wallsVtp(const World& w)
{
    std::vector<Vec2> ends;
    std::vector<int> index;
    for (size_t k = 0; k < w.wallStates().size(); ++k) {
        const WallState& ws = w.wallStates()[k];
        if (!ws.active) continue;
        ends.push_back(ws.a);
        ends.push_back(ws.b);
        index.push_back(int(k));
    }
    const size_t n = index.size();
    std::string s;
    pieceBegin(s, 2 * n, 0, n);
    s += "      <CellData Scalars=\"wall\">\n";
    dataArray(s, "Int32", "wall", 1, n, [&](size_t k, int) { return index[k]; });
    s += "      </CellData>\n";
    points(s, 2 * n, ends);
    cells(s, "Lines", n, 2);
    pieceEnd(s);
    return s;
}

std::string pvdCollection(const std::vector<std::pair<double, std::string>>& frames)
{
    std::string s = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
    for (const auto& [t, file] : frames)
        fmt::format_to(std::back_inserter(s),
                       "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t,
                       xmlAttribute(file));
    s += "  </Collection>\n</VTKFile>\n";
    return s;
}

} // namespace oh

#include "csv_writer.h"

#include <cstdlib>
#include <fmt/format.h>
#include <iterator>
#include <stdexcept>

#include "errors.h"

namespace oh {

namespace {

/// A text field, quoted when it holds a separator, a quote or a line break (RFC 4180).
std::string csvField(const std::string& text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char ch : text) {
        if (ch == '"') out += '"';
        out += ch;
    }
    return out + '"';
}

} // namespace

std::string wallProfileCsv(const World& w, const WallSensors& s, double t_s)
{
    std::vector<std::string> names;
    for (const WallDef& wd : w.walls()) names.push_back(wd.name);
    return wallProfileCsv(names, s, t_s);
}

std::string wallProfileCsv(const std::vector<std::string>& wall_names, const WallSensors& s, double t_s)
{
    std::string out = "wall,bin,centre_m,normal_pa,shear_pa,contacts,window_s\n";
    for (size_t k = 0; k < s.wallCount(); ++k) {
        const WallProfile p = s.profile(int(k), t_s);
        const std::string name = csvField(wall_names[k]);
        for (size_t b = 0; b < p.centre_m.size(); ++b)
            fmt::format_to(std::back_inserter(out), "{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                           name, b, p.centre_m[b], p.normal_pa[b], p.shear_pa[b], p.contacts[b],
                           p.window_s);
    }
    return out;
}

std::string particleStateCsv(const World& w)
{
    const Particles& p = w.particles();
    std::string out = "id,x_m,y_m,vx_m_s,vy_m_s,angle_rad,omega_rad_s,radius_m,mass_kg_m,contacts\n";
    for (size_t i = 0; i < p.size(); ++i)
        fmt::format_to(std::back_inserter(out),
                       "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", i,
                       p.pos[i].x(), p.pos[i].y(), p.vel[i].x(), p.vel[i].y(), p.angle[i], p.omega[i],
                       p.radius[i], p.mass[i], p.contact_count[i]);
    return out;
}

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void CsvTable::addRow(const std::vector<double>& values)
{
    if (values.size() != columns_.size())
        throw std::invalid_argument(fmt::format("CsvTable: row of {} values for {} columns",
                                                values.size(), columns_.size()));
    auto out = std::back_inserter(body_);
    for (size_t k = 0; k < values.size(); ++k) fmt::format_to(out, k ? ",{:.17g}" : "{:.17g}", values[k]);
    body_ += '\n';
    ++rows_;
}

void CsvTable::restoreRows(std::string rows, size_t count, const std::string& source)
{
    const auto refuse = [&](const std::string& why) { return InputError(fmt::format("{}: {}", source, why)); };
    if (count > rows.size() / 2) throw refuse(fmt::format("{} rows saved in {} bytes", count, rows.size()));  // a row is 2 bytes at least
    const char* c = rows.c_str();
    const char* const end = c + rows.size();
    for (size_t r = 0; r < count; ++r)
        for (size_t k = 0; k < columns_.size(); ++k) {
            char* after = nullptr;
            std::strtod(c, &after);
            if (after == c || after == end || *after != (k + 1 < columns_.size() ? ',' : '\n'))
                throw refuse(fmt::format("saved row {} is not {} numbers separated by commas", r + 1, columns_.size()));
            c = after + 1;
        }
    if (c != end) throw refuse(fmt::format("bytes after the {} rows saved", count));
    body_ = std::move(rows), rows_ = count;
}

std::vector<std::vector<double>> CsvTable::columnValues() const
{
    std::vector<std::vector<double>> out(columns_.size());
    const char* c = body_.c_str();
    for (size_t r = 0; r < rows_; ++r)
        for (size_t k = 0; k < columns_.size(); ++k) {
            char* end = nullptr;
            out[k].push_back(std::strtod(c, &end));
            c = end + 1; // past the comma or the newline
        }
    return out;
}

std::string CsvTable::str() const
{
    std::string out;
    for (size_t k = 0; k < columns_.size(); ++k) out += (k ? "," : "") + csvField(columns_[k]);
    return out + '\n' + body_;
}

} // namespace oh

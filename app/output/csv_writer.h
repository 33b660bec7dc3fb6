#pragma once
// CSV output: wall pressure profiles, the particle state, and a small table for time series.
// Doubles print as {:.17g}, so every value reads back exactly.
#include <string>
#include <vector>

#include "wall_sensors.h"
#include "world.h"

namespace oh {

/// Every bin of every wall: wall,bin,centre_m,normal_pa,shear_pa,contacts,window_s
/// (the sensors' means over their window up to t_s; see wall_sensors.h).
std::string wallProfileCsv(const World& w, const WallSensors& s, double t_s);
/// The same for walls given by name (in the sensors' order).
std::string wallProfileCsv(const std::vector<std::string>& wall_names, const WallSensors& s, double t_s);

/// One row per particle: id,x_m,y_m,vx_m_s,vy_m_s,angle_rad,omega_rad_s,radius_m,mass_kg_m,contacts
std::string particleStateCsv(const World& w);

/// A time series: fixed columns, rows of numbers.
class CsvTable {
public:
    explicit CsvTable(std::vector<std::string> columns);

    /// Throws std::invalid_argument when the row's length is not the number of columns.
    void addRow(const std::vector<double>& values);
    size_t rowCount() const { return rows_; }
    const std::vector<std::string>& columns() const { return columns_; }
    /// The values read back, one vector per column (exact: they were written with 17 digits).
    std::vector<std::vector<double>> columnValues() const;
    /// The header line and every row.
    std::string str() const;
    /// The rows alone, and putting them back (checkpoints carry the series written so far). Throws
    /// InputError naming `source` unless `rows` holds `count` rows of a number per column, as
    /// addRow writes them: columnValues reads them back without looking.
    const std::string& rows() const { return body_; }
    void restoreRows(std::string rows, size_t count, const std::string& source);

private:
    std::vector<std::string> columns_;
    std::string body_;
    size_t rows_ = 0;
};

} // namespace oh

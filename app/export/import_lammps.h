#pragma once
// `orehold import-lammps DIR --out RUNDIR`: reads what an exported deck left in DIR (scenario.toml
// from export-lammps, in.orehold for the time step and the dump stride, dump.walls.orehold with the
// wall contacts of the window) and writes RUNDIR/walls.csv, binned as orehold's sensors bin
// (csv_writer.h), so the report tools read LAMMPS's pressure profiles unchanged.
#include <string>

#include "wall_sensors.h"

namespace oh {

/// The wall contacts of an exported deck's dump, binned over the window. Throws InputError naming
/// the file and line of what does not read.
WallSensors importLammpsWalls(const std::string& dir, double* window_end_s);

int importLammpsCommand(const std::string& dir, const std::string& out_dir);

} // namespace oh

#!/usr/bin/env python3
"""Reads the sample outputs back with VTK's own XML readers, as ParaView would.

usage: vtk_readback.py WRITE_SAMPLE_OUTPUTS FOLDER
Runs the writer into FOLDER, then checks the files against the counts it wrote alongside,
polygons.vtp (polygon cells of a mixed disc and polygon scene) included.
"""
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def fail(message):
    sys.exit(f"vtk_readback: {message}")


def read(reader, path):
    """Runs a VTK reader on path; any VTK error or warning fails the test."""
    problems = []
    for event in ("ErrorEvent", "WarningEvent"):
        reader.AddObserver(event, lambda obj, ev: problems.append(ev))
    reader.SetFileName(str(path))
    reader.Update()
    if problems:
        fail(f"{path}: VTK reported {problems}")
    return reader.GetOutputDataObject(0)


def array(data, name, path):
    values = data.GetArray(name)
    if values is None:
        fail(f"{path}: no '{name}' array")
    return vtk_to_numpy(values)


def main():
    writer, folder = sys.argv[1], pathlib.Path(sys.argv[2])
    folder.mkdir(parents=True, exist_ok=True)
    subprocess.run([writer, str(folder)], check=True)
    lines = (folder / "counts.txt").read_text().splitlines()
    counts = {key: int(value) for key, value in (line.split() for line in lines)}

    path = folder / "particles.vtp"
    particles = read(vtkXMLPolyDataReader(), path)
    n = counts["particles"]
    if particles.GetNumberOfPoints() != n or particles.GetNumberOfVerts() != n:
        fail(f"{path}: {particles.GetNumberOfPoints()} points, {particles.GetNumberOfVerts()} verts;"
             f" expected {n}")
    radius = array(particles.GetPointData(), "radius", path)
    if not ((radius > 0) & (radius < 0.01)).all():
        fail(f"{path}: radius outside (0, 0.01) m: {radius.min()} .. {radius.max()}")
    for name, components in (("velocity", 3), ("omega", 1), ("contact_count", 1), ("force", 3),
                             ("locked", 1), ("angle", 1)):
        values = array(particles.GetPointData(), name, path)
        if values.shape[0] != counts["particles"] or (values.ndim == 2) != (components == 3):
            fail(f"{path}: '{name}' has shape {values.shape}")

    path = folder / "contacts.vtp"
    contacts = read(vtkXMLPolyDataReader(), path)
    if contacts.GetNumberOfLines() != counts["contacts"] or counts["contacts"] <= 0:
        fail(f"{path}: {contacts.GetNumberOfLines()} lines, expected {counts['contacts']} (> 0)")
    normal = array(contacts.GetCellData(), "normal_force", path)
    if normal.shape[0] != counts["contacts"] or not (normal >= 0).all():
        fail(f"{path}: normal_force has {normal.shape[0]} values, min {normal.min()}")
    array(contacts.GetCellData(), "tangential_force", path)
    array(contacts.GetCellData(), "sliding", path)

    path = folder / "walls.vtp"
    walls = read(vtkXMLPolyDataReader(), path)
    if walls.GetNumberOfLines() != counts["walls"]:
        fail(f"{path}: {walls.GetNumberOfLines()} lines, expected {counts['walls']}")

    # This VTK build wraps no collection reader: follow the .pvd by hand, as ParaView does
    # (file names relative to the .pvd's folder).
    path = folder / "particles.pvd"
    frames = ElementTree.parse(path).getroot().findall("./Collection/DataSet")
    if len(frames) != 1:
        fail(f"{path}: {len(frames)} frames, expected 1")
    frame = read(vtkXMLPolyDataReader(), path.parent / frames[0].get("file"))
    if frame.GetNumberOfPoints() != counts["particles"]:
        fail(f"{path}: its frame has {frame.GetNumberOfPoints()} points, expected {counts['particles']}")

    # The mixed scene: one polygon cell per polygonal particle, with its cell data; every
    # particle (disc or polygon) still one vertex in particles.vtp, flagged by is_polygon.
    path = folder / "polygons.vtp"
    polygons = read(vtkXMLPolyDataReader(), path)
    m = counts["polygons"]
    if polygons.GetNumberOfPolys() != m or m <= 0:
        fail(f"{path}: {polygons.GetNumberOfPolys()} polys, expected {m} (> 0)")
    if polygons.GetNumberOfCells() != m:
        fail(f"{path}: {polygons.GetNumberOfCells()} cells, expected {m}")
    for k in range(m):
        if not 3 <= polygons.GetCell(k).GetNumberOfPoints() <= 8:
            fail(f"{path}: polygon {k} has {polygons.GetCell(k).GetNumberOfPoints()} vertices")
    for name in ("particle_id", "speed", "contact_count"):
        values = array(polygons.GetCellData(), name, path)
        if values.shape[0] != m:
            fail(f"{path}: '{name}' has shape {values.shape}")

    path = folder / "mixed_particles.vtp"
    mixed = read(vtkXMLPolyDataReader(), path)
    if mixed.GetNumberOfPoints() != counts["mixed_particles"]:
        fail(f"{path}: {mixed.GetNumberOfPoints()} points, expected {counts['mixed_particles']}")
    flag = array(mixed.GetPointData(), "is_polygon", path)
    if int(flag.sum()) != m:
        fail(f"{path}: is_polygon marks {int(flag.sum())} particles, expected {m}")

    print(f"vtk_readback: {counts['particles']} particles, {counts['contacts']} contacts,"
          f" {counts['walls']} walls, {m} polygons read back")


if __name__ == "__main__":
    main()

// Writes the output scene's VTK files into the folder argv[1], for tests/vtk_readback.py to read
// with VTK itself: particles.vtp, contacts.vtp, walls.vtp, particles.pvd, and counts.txt with what
// the files must hold. Also snapshot.png / .svg, to look at. From a small scene of discs and
// polygons: polygons.vtp, mixed_particles.vtp (their counts in counts.txt too) and
// polygons.png / .svg.
#include <cstdio>
#include <fmt/format.h>

#include "atomic_file.h"
#include "output_scene.h"
#include "snapshot.h"
#include "vtk_writer.h"

int main(int argc, char** argv)
{
    using namespace oh;
    if (argc != 2) {
        std::fprintf(stderr, "usage: write_sample_outputs FOLDER\n");
        return 2;
    }
    try {
        const std::string dir = argv[1];
        const World w = test::outputScene();
        writeFileAtomically(dir + "/particles.vtp", particlesVtp(w));
        writeFileAtomically(dir + "/contacts.vtp", contactsVtp(w));
        writeFileAtomically(dir + "/walls.vtp", wallsVtp(w));
        writeFileAtomically(dir + "/particles.pvd", pvdCollection({{w.time(), "particles.vtp"}}));
        const World mixed = test::outputPolygonScene();
        writeFileAtomically(dir + "/polygons.vtp", polygonsVtp(mixed));
        writeFileAtomically(dir + "/mixed_particles.vtp", particlesVtp(mixed));
        size_t walls = 0;
        for (const WallState& s : w.wallStates()) walls += s.active;
        writeFileAtomically(dir + "/counts.txt",
                            fmt::format("particles {}\ncontacts {}\nwalls {}\n"
                                        "mixed_particles {}\npolygons {}\n",
                                        w.particles().size(), w.contacts().touchingCount(), walls,
                                        mixed.particles().size(), test::polygonCount(mixed)));
        renderSnapshot(w, SnapshotDef{}, dir + "/snapshot.png", dir + "/snapshot.svg");
        renderSnapshot(mixed, SnapshotDef{}, dir + "/polygons.png", dir + "/polygons.svg");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}

#pragma once
// Packing files: our CSV (header x,y,z,r), LAMMPS/LIGGGHTS text dumps (OVITO opens them), legacy VTK
// points for ParaView; and a reader that recognises the first two and plain whitespace `x y z r`.
#include <iosfwd>
#include <string>

#include "core/packing.hpp"
#include "core/vec.hpp"

namespace packbed {

void write_particles_csv(std::ostream& out, const Packing& packing);  // metres, full precision
void write_lammps_dump(std::ostream& out, const Packing& packing, const Vec3& box_lo, const Vec3& box_hi,
                       long timestep = 0);
void write_vtk(std::ostream& out, const Packing& packing);

// Format detected from the content: a first line starting with "ITEM:" is a dump (the last snapshot is
// read; columns from the ITEM: ATOMS header, radius or diameter, x/xu or scaled xs); a header line with
// x, y, z and r/radius/diameter is CSV; otherwise lines of x y z r. Malformed -> InputError
// "path:line: reason".
Packing read_packing(const std::string& path);

}  // namespace packbed

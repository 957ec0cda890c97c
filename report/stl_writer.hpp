#pragma once
// STL files: binary (80-byte header, little-endian float32) or ASCII (`solid NAME` ... `endsolid
// NAME`). Binary STL has no solid names, so a caller writes one file per named solid. Bodies are
// streamed one at a time (a bed of 40,000 spheres need not sit in memory as one mesh); the binary
// triangle count is patched into the header at the end, so the stream must be seekable (a file).
//
// Written by hand rather than with CGAL's STL writer: the ASCII solid must carry its name, bodies
// are streamed, and the coordinates are rounded to float32 the same way in both forms (ASCII prints
// the float's 9 significant digits, which read back to the same float), so both read back to the
// same triangles.
#include <cstddef>
#include <ostream>
#include <string>

#include "geometry/triangle_mesh.hpp"

namespace packbed {

class StlWriter {
 public:
  StlWriter(std::ostream& out, const std::string& name, bool ascii);  // writes the header
  void add(const TriangleMesh& body);
  void finish();  // the binary count or the ASCII `endsolid`; once, after the last add
  std::size_t triangles() const { return triangles_; }

 private:
  std::ostream& out_;
  std::string name_;
  bool ascii_;
  std::streampos count_at_;
  std::size_t triangles_ = 0;
};

// One mesh as one solid.
void write_stl(std::ostream& out, const TriangleMesh& mesh, const std::string& name, bool ascii);

}  // namespace packbed

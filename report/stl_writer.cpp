#include "report/stl_writer.hpp"

#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/number_text.hpp"

namespace packbed {
namespace {

// Little-endian whatever the host: STL's byte order is fixed.
void put_u32(std::ostream& out, std::uint32_t v) {
  const char bytes[4] = {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff),
                         static_cast<char>((v >> 16) & 0xff), static_cast<char>((v >> 24) & 0xff)};
  out.write(bytes, 4);
}

void put_float(std::ostream& out, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  put_u32(out, bits);
}

std::string float_text(double v) { return number_text(static_cast<float>(v), 9); }

void put_vector(std::ostream& out, const char* keyword, const Vec3& v) {
  out << keyword << ' ' << float_text(v.x()) << ' ' << float_text(v.y()) << ' ' << float_text(v.z()) << '\n';
}

}  // namespace

StlWriter::StlWriter(std::ostream& out, const std::string& name, bool ascii)
    : out_(out), name_(name), ascii_(ascii) {
  if (ascii_) {
    out_ << "solid " << name_ << '\n';
    return;
  }
  // The header must not start with "solid": some readers would take the file for ASCII.
  std::string header = "packbed binary STL: " + name_;
  header.resize(80, ' ');
  out_.write(header.data(), 80);
  count_at_ = out_.tellp();
  put_u32(out_, 0);
}

void StlWriter::add(const TriangleMesh& body) {
  for (std::size_t t = 0; t < body.size(); ++t) {
    const Vec3 n = triangle_normal(body, t);
    if (ascii_) {
      put_vector(out_, "facet normal", n);
      out_ << "outer loop\n";
      for (std::int32_t v : body.triangles[t]) put_vector(out_, "vertex", body.vertices[v]);
      out_ << "endloop\nendfacet\n";
      continue;
    }
    for (int k = 0; k < 3; ++k) put_float(out_, n[k]);
    for (std::int32_t v : body.triangles[t])
      for (int k = 0; k < 3; ++k) put_float(out_, body.vertices[v][k]);
    out_.write("\0\0", 2);  // attribute byte count
  }
  triangles_ += body.size();
}

void StlWriter::finish() {
  if (ascii_) {
    out_ << "endsolid " << name_ << '\n';
    return;
  }
  if (triangles_ > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("STL solid " + name_ + ": more triangles than binary STL can count");
  const std::streampos end = out_.tellp();
  if (count_at_ == std::streampos(-1) || end == std::streampos(-1))
    throw std::logic_error("StlWriter: binary STL needs a seekable stream");
  out_.seekp(count_at_);
  put_u32(out_, static_cast<std::uint32_t>(triangles_));
  out_.seekp(end);
}

void write_stl(std::ostream& out, const TriangleMesh& mesh, const std::string& name, bool ascii) {
  StlWriter w(out, name, ascii);
  w.add(mesh);
  w.finish();
}

}  // namespace packbed

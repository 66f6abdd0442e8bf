#pragma once
// A VTK XML file of fixed layout, serialised once by VTK's own writer and rewritten in place:
// the scene of a transient changes only in its values (points, displacements, forces, time),
// never in its sizes, so every step's file is the first one with those arrays' bytes replaced.
// A step then costs filling the arrays and one write, not a VTK serialisation (doc/performance.md,
// "VTK output"). The image must be VTK's appended raw format without compression and with UInt64
// block headers (configure the writer with vtk_image_settings()); the RangeMin/RangeMax
// attributes VTK writes are removed from the header, since they would describe the first step only.
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

class vtkXMLWriter;

namespace hygear::output {

/// Sets w to the format VtkFileImage reads: appended, raw, uncompressed, UInt64 headers, Int32
/// ids, into an output string.
void vtk_image_settings(vtkXMLWriter* w);

class VtkFileImage {
 public:
  /// Where an array's values are in the image.
  struct Span {
    std::size_t offset = 0;  ///< first byte of the values
    std::size_t bytes = 0;
  };

  VtkFileImage() = default;
  /// Runs w (configured by vtk_image_settings) and keeps its output. Throws OutputError when
  /// VTK fails, std::logic_error when the output is not in the expected format.
  explicit VtkFileImage(vtkXMLWriter* w);
  /// From serialised text (for tests).
  explicit VtkFileImage(std::string serialised);

  /// The values of the one array called name of VTK type type ("Float32", "Float64", ...),
  /// holding bytes bytes. Throws std::logic_error when there is no such array, more than one,
  /// or its type or size differ.
  Span span(const std::string& name, const std::string& type, std::size_t bytes) const;
  /// Copies span.bytes bytes from values into the image.
  void set(const Span& s, const void* values) { std::memcpy(&image_[s.offset], values, s.bytes); }

  std::string_view text() const { return image_; }
  std::size_t size() const { return image_.size(); }

 private:
  void parse();

  std::string image_;
  std::size_t data_start_ = 0;  ///< the byte after the '_' that opens the appended data
};

}  // namespace hygear::output

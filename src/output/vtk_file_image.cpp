#include "output/vtk_file_image.hpp"

#include <cstdint>
#include <regex>
#include <stdexcept>

#include <vtkXMLWriter.h>

#include "core/errors.hpp"

namespace hygear::output {

namespace {

constexpr std::string_view kAppended = "<AppendedData encoding=\"raw\">";

/// The value of attribute key in the XML element element, or "" when absent.
std::string attribute(std::string_view element, const std::string& key) {
  const std::string pattern = " " + key + "=\"";
  const std::size_t at = element.find(pattern);
  if (at == std::string_view::npos) return "";
  const std::size_t begin = at + pattern.size(), end = element.find('"', begin);
  return std::string(element.substr(begin, end - begin));
}

}  // namespace

void vtk_image_settings(vtkXMLWriter* w) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToNone();
  w->SetHeaderTypeToUInt64();
  w->SetIdTypeToInt32();
  w->WriteToOutputStringOn();
}

VtkFileImage::VtkFileImage(vtkXMLWriter* w) {
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw OutputError("VTK output: " + std::string(w->GetClassName()) +
                      " failed to serialise the scene");
  image_ = w->GetOutputString();
  parse();
}

VtkFileImage::VtkFileImage(std::string serialised) : image_(std::move(serialised)) {
  parse();
}

void VtkFileImage::parse() {
  std::size_t at = image_.find(kAppended);
  if (at == std::string::npos || image_.find("compressor=") < at ||
      image_.find("header_type=\"UInt64\"") > at)
    throw std::logic_error("VtkFileImage: not VTK's raw appended format with UInt64 headers");
  // Ranges of the first step's values would mislabel every later one: drop them (the offsets
  // count from the appended data, so the header may shrink).
  static const std::regex range(" +Range(Min|Max)=\"[^\"]*\"");
  image_ = std::regex_replace(image_.substr(0, at), range, "") + image_.substr(at);
  at = image_.find(kAppended);
  data_start_ = image_.find('_', at + kAppended.size());
  if (data_start_ == std::string::npos)
    throw std::logic_error("VtkFileImage: no '_' opens the appended data");
  data_start_ += 1;
}

VtkFileImage::Span VtkFileImage::span(const std::string& name, const std::string& type,
                                      std::size_t bytes) const {
  const std::string key = " Name=\"" + name + "\"";
  const std::string_view header = std::string_view(image_).substr(0, data_start_);
  const std::size_t at = header.find(key);
  if (at == std::string_view::npos || header.find(key, at + 1) != std::string_view::npos)
    throw std::logic_error("VtkFileImage: no single array '" + name + "'");
  const std::size_t begin = header.rfind('<', at), end = header.find('>', at);
  const std::string_view element = header.substr(begin, end - begin);
  if (attribute(element, "type") != type || attribute(element, "format") != "appended")
    throw std::logic_error("VtkFileImage: array '" + name + "' is not appended " + type);
  const std::size_t block = data_start_ + std::stoull(attribute(element, "offset"));
  std::uint64_t count = 0;
  if (block + sizeof count > image_.size())
    throw std::logic_error("VtkFileImage: array '" + name + "' lies past the end");
  std::memcpy(&count, &image_[block], sizeof count);
  if (count != bytes || block + sizeof count + bytes > image_.size())
    throw std::logic_error("VtkFileImage: array '" + name + "' holds " + std::to_string(count) +
                           " bytes, expected " + std::to_string(bytes));
  return {block + sizeof count, bytes};
}

}  // namespace hygear::output

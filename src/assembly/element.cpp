#include "assembly/element.hpp"

namespace hygear {

const char* element_kind_name(ElementKind kind) {
  switch (kind) {
    case ElementKind::Mesh:
      return "mesh";
    case ElementKind::Bearing:
      return "bearing";
    case ElementKind::Shaft:
      return "shaft";
    case ElementKind::Inertial:
      return "inertial";
    case ElementKind::Ring:
      return "ring";
    case ElementKind::RingSupport:
      return "ring-support";
    case ElementKind::Housing:
      return "housing";
  }
  return "?";
}

}  // namespace hygear

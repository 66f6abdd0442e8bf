#include "model/body.hpp"

namespace hygear {

const char* body_role_name(BodyRole role) {
  switch (role) {
    case BodyRole::Sun:
      return "sun";
    case BodyRole::Ring:
      return "ring";
    case BodyRole::Carrier:
      return "carrier";
    case BodyRole::Planet:
      return "planet";
    case BodyRole::Gear:
      return "gear";
    case BodyRole::Other:
      return "other";
    case BodyRole::ShaftNode:
      return "shaft-node";
    case BodyRole::Housing:
      return "housing";
  }
  return "?";
}

}  // namespace hygear

#include "animation/species_response.h"

namespace seedwood::core {

AnimationParams speciesAnimationParams(const AnimationParams& base, const SpeciesPhysics& physics) {
  AnimationParams p = base;
  p.stiffnessCoeff = base.stiffnessCoeff * physics.stiffnessScale;
  p.massCoeff = base.massCoeff * physics.massScale;
  p.dampingTime = physics.dampingTime;
  p.grabForceLimit = physics.grabStrength;
  p.settleTime = physics.settleTime;
  p.blendTime = physics.blendTime;
  return p;
}

}  // namespace seedwood::core

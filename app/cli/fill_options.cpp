#include "app/cli/fill_options.h"

namespace chaoreo::cli {

void FillOptions::addTo(CLI::App& command) {
  command
      .add_option("--seam-half-life", exemplar.seams.halfLifeSeconds,
                  "Half-life of the seams' velocity offset, seconds (0 = no seams)")
      ->capture_default_str();
  command.add_option("--warps", exemplar.warps, "Time warps tried for each corpus walk")
      ->delimiter(',')
      ->capture_default_str();
  command
      .add_option("--end-weight", exemplar.endWeight,
                  "Cost of a walk's squared angle to both known frames")
      ->capture_default_str();
  command
      .add_option("--velocity-weight", exemplar.velocityWeight,
                  "Cost of a walk's squared velocity difference to the context")
      ->capture_default_str();
  command
      .add_option("--likelihood-weight", exemplar.likelihoodWeight,
                  "Cost of a walk's mean -log P per frame under the grammar")
      ->capture_default_str();
  command
      .add_option("--coordination-weight", exemplar.coordinationWeight,
                  "Cost of a walk's mean -log P(child | parent's walk)")
      ->capture_default_str();
  command
      .add_option("--straight-weight", exemplar.straightWeight,
                  "Cost of the bent walk's squared angle to the SLERP line")
      ->capture_default_str();
  command.add_flag("--short-turns,!--long-turns", exemplar.shortTurns,
                   "The root's walk turns the short way round to the target, as SLERP does");
  command
      .add_option("--body-weight", exemplar.bodyWeight,
                  "The root's walk answers for the body: other joints' fit times this")
      ->capture_default_str();
  command
      .add_option(
          "--travel-weight", exemplar.travelWeight,
          "Cost of the root walk's travel differing from the context's (rest heights squared)")
      ->capture_default_str();
  command
      .add_option(
          "--parent-walk-factor", exemplar.parentWalkFactor,
          "A joint keeps its parent's walk at this factor times its cost (1 = no preference)")
      ->capture_default_str();
  command
      .add_option("--gain-falloff", exemplar.gainFalloffFrames,
                  "Gains divided by (1 + gap frames / this); 0 = off")
      ->capture_default_str();
  command
      .add_option("--detail-gain", exemplar.detailGain,
                  "Residual form: 0 = SLERP line, 1 = the corpus walk bent onto both ends")
      ->capture_default_str();
  command.add_option("--root-gain", exemplar.rootGain, "The same for the root's rotation")
      ->capture_default_str();
  command
      .add_option("--root-yaw-gain", exemplar.rootYawGain,
                  "The same for the root's turn about the vertical alone (< 0 = --root-gain)")
      ->capture_default_str();
  command
      .add_option("--root-travel-gain", exemplar.rootTravelGain,
                  "Root translation: 0 = LERP, 1 = the walk's own travel")
      ->capture_default_str();
  command.add_flag("--foot-lock,!--no-foot-lock", exemplar.footLock.enabled,
                   "Hold planted feet still through the fill by leg IK (docs/search.md)");
  command
      .add_option("--foot-lock-fill-speed", exemplar.footLock.fillSpeed,
                  "A low fill foot faster than this (body heights/s) is swinging, not planted")
      ->capture_default_str();
  command
      .add_option("--foot-lock-height", exemplar.footLock.contactHeight,
                  "A foot this close to the floor (body heights) may be planted")
      ->capture_default_str();
}

}  // namespace chaoreo::cli

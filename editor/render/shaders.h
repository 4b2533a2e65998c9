#pragma once
/// GLSL 3.30 sources of the renderer, as chunks concatenated by linkProgram:
/// every stage starts with kGlslVersion + kGlslCommon; fragment stages that light add kGlslLighting. Tree vertex
/// stages of both paths (CPU meshes, and the GPU path's rest meshes + palette) end in kGlslMeshOutput, and the
/// shadow pass uses the same stages with uViewProj set to the light's view-projection.

namespace seedwood::editor {

/// "#version 330 core" line.
extern const char* const kGlslVersion;
/// Scene uniforms, hashing and value noise, sky radiance, hemispheric ambient. Any stage.
extern const char* const kGlslCommon;
/// Sun shadow lookup, fog, tone mapping and gamma. Fragment stages only (uses derivatives).
extern const char* const kGlslLighting;
/// leafSilhouette(uv, shape): > 0 inside the leaf blade or petiole. Shared by the colour and shadow passes.
extern const char* const kGlslLeafShape;

/// emitMeshVertex(world, normal, uv, colour): the end of every tree vertex stage (colour variation, outputs).
/// Needs kGlslCommon.
extern const char* const kGlslMeshOutput;
/// Bark and leaves vertex stage (MeshVertex attributes 0..3); needs kGlslMeshOutput.
extern const char* const kMeshVertexShader;
/// The GPU path's branch palette (docs/gpu-path.md): uPalette, uPaletteBase, rotateByQuaternion.
extern const char* const kGlslPalette;
/// The GPU path's compact vertices (core/mesh/packed_rest_mesh.h): uBoxMin, uBoxExtent, restPosition,
/// octahedralDecode.
extern const char* const kGlslPackedRest;
/// GPU path, bark: packed rest-mesh vertex (PackedBarkVertex, attributes 0..4) bent by the palette; needs
/// kGlslPalette and kGlslPackedRest.
extern const char* const kRestBarkVertexShader;
/// GPU path, leaves: one instance per packed rest leaf quad (PackedLeaf, attributes 0..6), rebuilt in the world
/// from the palette.
extern const char* const kRestLeafVertexShader;
/// Lit bark with a procedural streak pattern and derivative bump.
extern const char* const kBarkFragmentShader;
/// Alpha-tested, two-sided, translucent leaves.
extern const char* const kLeafFragmentShader;

/// Shadow pass vertex stage (light space).
extern const char* const kShadowVertexShader;
/// Shadow pass for opaque bark: depth only.
extern const char* const kShadowBarkFragmentShader;
/// Shadow pass for leaves: discards outside the silhouette so leaf shadows have the leaf's shape.
extern const char* const kShadowLeafFragmentShader;

/// Full-screen triangle from gl_VertexID.
extern const char* const kSkyVertexShader;
/// Horizon-to-zenith gradient, sun disk and glow.
extern const char* const kSkyFragmentShader;

/// Ground square at z = 0 from gl_VertexID (triangle strip of 4), faded to a disk by fog.
extern const char* const kGroundVertexShader;
/// Procedural grass and soil, shadowed and fogged.
extern const char* const kGroundFragmentShader;

/// Debug lines: position + RGBA8 colour.
extern const char* const kLineVertexShader;
/// Debug lines: unlit, gamma only.
extern const char* const kLineFragmentShader;

}  // namespace seedwood::editor

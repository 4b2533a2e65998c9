#pragma once
/// Seedwood for a game runtime: the one header to include. Trees are grown from seeds (species
/// parameters + a 32-bit seed), animated by wind and touch with the hybrid procedural / physical model of
/// "An Interactive Forest" (Di Giacomo, Capo, Faure 2001), thinned by geometric LOD to a triangle budget
/// and meshed into two merged buffers per frame. docs/runtime.md is the guide; in short:
///
///   Forest forest(desc);                          // ForestDesc from a pack or JSON (io/)
///   forest.setJobSystem(&pool);                   // optional: ThreadPool or the game's own JobSystem
///   LodBudget budget;                             // triangle budget (targetTriangles)
///   every frame:
///     LodView view = makeLodView(viewMatrix, projectionMatrix, viewportHeight);
///     forest.update(time, dt, view);              // wind, grabs, physics
///     mesh.clear();
///     forest.appendMesh(view, &budget, mesh);     // bark + leaves, MeshVertex (36 bytes, mesh/mesh.h)
///     draw mesh.bark (opaque) and mesh.leaves (alpha-tested); drawnTrees() gives per-tree ranges
///
/// Conventions: metres, seconds, world z up (view/up_axis.h converts for y-up engines), right-handed,
/// OpenGL clip space. Everything here is in namespace seedwood::core except version(). GLM is part of
/// the API (vectors and matrices); no other third-party type appears in these headers.
/// Headers not reachable from here are internal and may change in any release.
#include <seedwood/version.h>

#include <seedwood/forest/forest.h>       // Forest, ForestSettings, MeshPolicy, TreeDraw, TreeId
#include <seedwood/forest/forest_desc.h>  // ForestDesc, TreeInstance, SpeciesEntry
#include <seedwood/forest/picking.h>      // pickBranch: a ray against every tree's branches
#include <seedwood/io/forest_io.h>        // parseForest (species through a SpeciesResolver), loadForestFile
#include <seedwood/io/seed_pack.h>        // loadPack: a .swpack from memory; writePack
#include <seedwood/io/species_io.h>       // parseSpecies, loadSpeciesFile, writeSpecies
#include <seedwood/lod/lod_budget.h>      // LodBudget: the triangle budget's feedback loop
#include <seedwood/lod/lod_view.h>        // LodView, makeLodView (orbit camera or view/projection matrices)
#include <seedwood/mesh/mesh.h>           // Mesh, MeshVertex (the vertex format)
#include <seedwood/parallel/job_system.h> // JobSystem: run the forest's loops on the game's jobs
#include <seedwood/parallel/thread_pool.h>  // ThreadPool: the default JobSystem
#include <seedwood/skeleton/generate_skeleton.h>  // generateSkeleton, hashSkeleton
#include <seedwood/view/camera.h>         // Camera (orbit), cameraRay
#include <seedwood/view/up_axis.h>        // zUpToYUp, yUpToZUp

#include "app/app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <imgui.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "app/apply_authoring_edits.h"
#include "app/file_browser.h"
#include "app/panels.h"
#include "app/plots_window.h"
#include "app/preset_browser.h"
#include "app/scene_lines.h"
#include "app/variation_gallery.h"
#include "app/script/item_registry.h"
#include "forest/picking.h"
#include "io/forest_io.h"
#include "math/rng.h"
#include "widgets/wind_editor.h"

namespace seedwood::editor {
namespace {

/// Keeps the selection inside the document after removals, undo or open.
void clampSelection(App& app) {
  const core::ForestDesc& f = app.document.forest;
  Selection& s = app.selection;
  if (s.kind == Selection::Kind::Tree && s.index >= f.trees.size()) s = {};
  if (s.kind == Selection::Kind::Wind && s.index >= f.winds.size()) s = {};
  if (s.kind == Selection::Kind::Species && s.index >= f.species.size()) s = {};
  if (s.species >= f.species.size()) s.species = 0;
}

/// What the scene runs: the document, or while numbers of it are out of range (a file opened for repair),
/// a copy with those numbers at their defaults (core::withForestValuesInRange).
const core::ForestDesc& runnableForest(App& app) {
  app.forestProblems = core::forestValueProblems(app.document.forest, app.document.path);
  if (app.forestProblems.empty()) return app.document.forest;
  app.runnable = core::withForestValuesInRange(app.document.forest);
  return app.runnable;
}

/// An edit that would take the forest over the memory limit of forest files (core::kMaxForestBytes), or further over
/// it, is undone before the scene builds anything, with a message: the editor never makes a forest file that
/// opening would refuse (estimated as opening does: core::estimateOpenedForestBytes). The first document (opened, so
/// within the limit: core::loadSceneFile holds seed packs to it too) is accepted as it is.
void refuseEditsOverMemoryLimit(App& app) {
  core::ForestDesc& doc = app.document.forest;
  if (app.withinMemoryLimit && doc == app.withinMemoryLimit->forest) return;
  const double bytes = core::estimateOpenedForestBytes(doc);
  if (!app.withinMemoryLimit || bytes <= core::kMaxForestBytes || bytes <= app.withinMemoryLimit->bytes) {
    app.withinMemoryLimit = App::WithinMemoryLimit{doc, bytes};
    return;
  }
  app.messages.status = "Not applied: " + core::forestBytesProblem(bytes);
  if (app.view.grab.active) endGrab(app);
  doc = app.withinMemoryLimit->forest;
  clampSelection(app);
}

/// Starts over on `doc`: history, selection, view, clock and scene (rebuilt, or `built` from the same desc).
void adoptDocument(App& app, Document doc, std::unique_ptr<SceneCache> built = nullptr) {
  if (app.view.grab.active) endGrab(app);
  dropRecovery(app.autosave);  // the old document was saved or its changes discarded by the user
  app.document = std::move(doc);
  app.withinMemoryLimit.reset();  // accepted as opened
  resetHistory(app.history, app.document.forest);
  app.selection = {};
  const core::ForestDesc& runs = runnableForest(app);
  app.view.camera = runs.camera;
  app.view.map.fitted = false;
  app.clock.time = 0;
  float end = 0;
  for (const core::WindPrimitive& w : runs.winds) {
    if (w.trajectory.keys.size() >= 2 && w.trajectory.speed > 0.0f) {
      end = std::max(end, (w.trajectory.keys.back().time - w.trajectory.keys.front().time) / w.trajectory.speed);
    }
  }
  app.clock.duration = end > 1.0f ? end : 20.0f;
  if (built) {
    const uint32_t epoch = app.scene.gpuEpoch;
    app.scene = std::move(*built);
    app.scene.gpuEpoch = epoch + 1;  // other trees than the renderer holds
  } else {
    rebuildScene(app.scene, runs);
  }
}

uint32_t freshSeed(const core::ForestDesc& f) {
  uint32_t seed = 1;
  for (const core::TreeInstance& t : f.trees) seed = std::max(seed, t.seed + 1);
  return seed;
}

/// The trees the panels and overlays read between updates (the selected tree, the plotted one) stay built, in
/// view or not: the forest is bounded by the view (viewportForestSettings), and would reduce them when idle.
void keepShownTreesResident(App& app) {
  core::Forest& forest = app.scene.forest;
  if (app.selection.kind == Selection::Kind::Tree && app.selection.index < forest.treeCount()) {
    forest.makeResident(core::TreeId{app.selection.index});
  }
  const PlotsState& plots = app.view.authoring.plots;
  if (plots.open && plots.tree.value < forest.treeCount()) forest.makeResident(plots.tree);
}

void frameAll(App& app) {
  core::Forest& forest = app.scene.forest;
  if (forest.treeCount() == 0) return;
  // The forest is bounded by the view: a tree not built has only the sphere its species bounds (any seed, any pose),
  // several times the tree. Such a tree counts as the largest built tree of its species does, per unit of scale
  // (SceneCache::speciesExtents: its sphere's radius and height above the root), one tree of a species never
  // measured built and measured first.
  const std::vector<core::TreeInstance>& trees = forest.desc().trees;
  std::vector<SpeciesExtent>& extents = app.scene.speciesExtents;
  extents.resize(forest.desc().species.size());
  for (uint32_t i = 0; i < trees.size(); ++i) {
    const core::TreeId t{i};
    if (trees[i].species >= extents.size() || extents[trees[i].species].radius > 0.0f) continue;
    forest.makeResident(t);
    measureSphere(forest.bounds(t), trees[i], extents[trees[i].species]);
  }
  glm::vec3 lo{1e30f}, hi{-1e30f};
  for (uint32_t i = 0; i < forest.treeCount(); ++i) {
    const core::TreeId t{i};
    core::BoundingSphere b = forest.bounds(t);
    if (!forest.treeResident(t) && i < trees.size() && trees[i].species < extents.size() &&
        extents[trees[i].species].radius > 0.0f) {
      b = standInSphere(extents[trees[i].species], trees[i]);
    }
    lo = glm::min(lo, b.center - glm::vec3(b.radius));
    hi = glm::max(hi, b.center + glm::vec3(b.radius));
  }
  lo.z = std::max(lo.z, 0.0f);
  app.view.camera = core::frameBox(app.view.camera, lo, hi);
}

void applyAction(App& app, const EditAction& a) {
  core::ForestDesc& f = app.document.forest;
  bool structural = true;  // edits the document: one undo step
  switch (a.kind) {
    case EditAction::Kind::AddTree: {
      if (f.species.empty()) break;
      core::TreeInstance t;
      t.species = std::min<uint32_t>(a.index, static_cast<uint32_t>(f.species.size() - 1));
      t.seed = freshSeed(f);
      const float angle = static_cast<float>(core::mix64(t.seed) % 360u) * 0.0174533f;
      t.transform.position = {app.view.camera.target.x + 4.0f * std::cos(angle),
                              app.view.camera.target.y + 4.0f * std::sin(angle), 0.0f};
      t.transform.yaw = static_cast<float>(core::mix64(t.seed + 7u) % 360u);
      f.trees.push_back(t);
      app.selection = {Selection::Kind::Tree, static_cast<uint32_t>(f.trees.size() - 1), t.species};
      break;
    }
    case EditAction::Kind::DuplicateTree: {
      if (a.index >= f.trees.size()) break;
      core::TreeInstance t = f.trees[a.index];
      t.seed = freshSeed(f);
      t.transform.position.x += 3.0f;
      f.trees.push_back(t);
      app.selection = {Selection::Kind::Tree, static_cast<uint32_t>(f.trees.size() - 1), t.species};
      break;
    }
    case EditAction::Kind::RemoveTree:
      if (a.index >= f.trees.size()) break;
      if (app.view.grab.active) endGrab(app);
      f.trees.erase(f.trees.begin() + a.index);
      app.selection = {};
      break;
    case EditAction::Kind::AddWind: {
      core::WindPrimitive w;
      w.name = "wind " + std::to_string(f.winds.size() + 1);
      const glm::vec2 c{app.view.camera.target.x, app.view.camera.target.y};
      w.trajectory.keys = {{0.0f, c - glm::vec2(15.0f, 0.0f)}, {10.0f, c + glm::vec2(15.0f, 0.0f)}};
      f.winds.push_back(w);
      app.selection = {Selection::Kind::Wind, static_cast<uint32_t>(f.winds.size() - 1), app.selection.species};
      break;
    }
    case EditAction::Kind::RemoveWind:
      if (a.index >= f.winds.size()) break;
      f.winds.erase(f.winds.begin() + a.index);
      app.selection = {};
      break;
    case EditAction::Kind::AddKey: {
      if (a.index >= f.winds.size()) break;
      core::Trajectory& path = f.winds[a.index].trajectory;
      const glm::vec2 last = path.keys.empty() ? glm::vec2(0.0f) : path.keys.back().center;
      widgets::appendTrajectoryKey(path, last + glm::vec2(10.0f, 0.0f));
      break;
    }
    case EditAction::Kind::RemoveKey:
      if (a.index >= f.winds.size() || a.key >= f.winds[a.index].trajectory.keys.size()) break;
      f.winds[a.index].trajectory.keys.erase(f.winds[a.index].trajectory.keys.begin() + a.key);
      break;
    case EditAction::Kind::AddSpecies: {
      core::SpeciesEntry s = a.index < f.species.size() ? f.species[a.index] : core::SpeciesEntry{};
      s.id = (s.id.empty() ? std::string("species") : s.id) + "-" + std::to_string(f.species.size() + 1);
      s.path.clear();  // embedded until saved to a file of its own
      f.species.push_back(s);
      app.selection = {Selection::Kind::Species, static_cast<uint32_t>(f.species.size() - 1),
                       static_cast<uint32_t>(f.species.size() - 1)};
      break;
    }
    case EditAction::Kind::StoreCamera: f.camera = app.view.camera; break;
    case EditAction::Kind::FrameAll: frameAll(app); structural = false; break;
    case EditAction::Kind::New: adoptDocument(app, newDocument()); structural = false; break;
    case EditAction::Kind::Open: startOpen(app, a.path); structural = false; break;
    case EditAction::Kind::Save: saveFromApp(app, ""); structural = false; break;
    case EditAction::Kind::SaveAs: saveFromApp(app, a.path); structural = false; break;
    case EditAction::Kind::SaveAsForest:
      saveFromApp(app, a.path, SaveRequest{core::DocumentKind::Forest, false, std::nullopt});
      structural = false;
      break;
    case EditAction::Kind::Undo: undoEdit(app); structural = false; break;
    case EditAction::Kind::Redo: redoEdit(app); structural = false; break;
    case EditAction::Kind::Quit:
      if (app.exporting) {  // quitting would cancel it: quit once it is written instead (export_job.h)
        app.quitAfterExport = true;
        app.messages.status = "Quitting once " + app.exporting->path() + " is written";
      } else {
        app.quit = true;
      }
      structural = false;
      break;
  }
  if (structural) app.pendingCommit = true;
}

/// Where the ray through viewport pixel `px` meets the grab plane (the anchor when parallel).
glm::vec3 grabPlanePoint(const App& app, glm::vec2 px) {
  const core::Ray ray = core::cameraRay(app.view.camera, px.x, px.y, app.view.viewportSize.x, app.view.viewportSize.y);
  const GrabGesture& g = app.view.grab;
  const float denom = glm::dot(ray.direction, g.planeNormal);
  if (std::abs(denom) < 1e-5f) return g.anchor;
  const float t = glm::dot(g.anchor - ray.origin, g.planeNormal) / denom;
  return t > 0.0f ? ray.origin + t * ray.direction : g.anchor;
}

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Whether the viewport texture already shows this frame (GPU path: same camera, size, settings, lines, trees
/// and palette); records this frame as shown when not. The CPU path always redraws.
bool viewportImageCurrent(App& app, int w, int h, int samples) {
  App::ViewportImageKey& k = app.shownImage;
  if (!app.scene.gpuDrawn) {
    k.valid = false;
    return false;
  }
  const core::GpuForest& gpu = *app.scene.gpu;
  const std::span<const core::PaletteEntry> palette = gpu.palette();
  const std::span<const LineVertex> lines = app.scene.lines;
  bool same = k.valid && k.epoch == app.scene.gpuEpoch && k.width == w && k.height == h && k.samples == samples &&
              k.camera == app.view.camera && k.render == app.view.render && k.trees.size() == 2 * gpu.drawn().size() &&
              k.palette.size() == palette.size() && k.lines.size() == lines.size() &&
              std::memcmp(k.palette.data(), palette.data(), palette.size_bytes()) == 0 &&
              std::memcmp(k.lines.data(), lines.data(), lines.size_bytes()) == 0;
  for (size_t j = 0; same && j < gpu.drawn().size(); ++j) {
    const uint32_t i = gpu.drawn()[j];
    same = k.trees[2 * j] == i && k.trees[2 * j + 1] == gpu.restVersion(core::TreeId{i});
  }
  if (same) return true;
  k.camera = app.view.camera;
  k.width = w, k.height = h, k.samples = samples;
  k.render = app.view.render;
  k.lines.assign(lines.begin(), lines.end());
  k.trees.clear();
  for (const uint32_t i : gpu.drawn()) k.trees.insert(k.trees.end(), {i, gpu.restVersion(core::TreeId{i})});
  k.palette.assign(palette.begin(), palette.end());
  k.epoch = app.scene.gpuEpoch;
  k.valid = true;
  return false;
}

void renderViewport(App& app, bool moving) {
  ViewportQuality& q = app.view.quality;
  const bool cheap = q.softwareRenderer && q.cheapWhileMoving && moving;
  q.samplesUsed = cheap ? 0 : q.samples;
  q.scaleUsed = cheap ? std::clamp(q.movingScale, 0.25f, 1.0f) : 1.0f;
  const int w = static_cast<int>(std::round(app.view.viewportSize.x * q.scaleUsed));
  const int h = static_cast<int>(std::round(app.view.viewportSize.y * q.scaleUsed));
  if (w <= 0 || h <= 0) return;
  if (viewportImageCurrent(app, w, h, q.samplesUsed)) {
    ++q.framesSkipped;
    return;
  }
  app.viewport.begin(w, h, q.samplesUsed);
  RenderSettings settings = app.view.render;
  if (cheap) settings.shadowFilter = 0, settings.shadowReuseFrames = 2;
  if (app.scene.gpuDrawn) {
    if (app.drawnGpuEpoch != app.scene.gpuEpoch) {
      app.renderer.forgetRestMeshes();  // a new GpuForest: its versions start over
      app.drawnGpuEpoch = app.scene.gpuEpoch;
    }
    app.renderer.draw(*app.scene.gpu, app.view.camera, w, h, settings, app.scene.lines);
  } else {
    app.renderer.draw(app.scene.mesh, app.view.camera, w, h, settings, app.scene.lines);
  }
  app.viewport.end();
}

/// The adaptive budget: scaled towards the frame-time target by the square root of the ratio, at most
/// 15 % a frame, so one slow frame (a regeneration) does not collapse the detail. On a software renderer the
/// cost is the whole last frame on the wall clock (drawing the UI is a third of it there), elsewhere the
/// scene's part (update, mesh, viewport), which a vsync wait does not inflate.
void adaptBudget(App& app) {
  ViewportLod& lod = app.view.lod;
  const double cost = app.view.quality.softwareRenderer && app.stats.frameMs > 0.0
                          ? app.stats.frameMs
                          : app.stats.updateMs + app.stats.meshMs + app.stats.viewportMs;
  if (!lod.enabled || !lod.adaptive || cost <= 0.0) return;
  const double ratio = std::clamp(std::sqrt(static_cast<double>(lod.targetMs) / cost), 0.85, 1.15);
  const double budget = std::clamp(lod.triangleBudget * ratio, static_cast<double>(lod.minBudget),
                                   static_cast<double>(lod.maxBudget));
  lod.triangleBudget = static_cast<int>(budget);
}

/// After an open: a file opened for repair lists its problems in the modal (the fields are red in the
/// Species panel; the trees show the defaults until the values are fixed).
void announceRepairs(App& app, const std::string& path) {
  const std::vector<core::LoadError>& repairs = app.document.repairs;
  if (repairs.empty()) return;
  app.messages.modalTitle = "Opened " + path + " for repair";
  const bool one = repairs.size() == 1;
  app.messages.modalText = std::to_string(repairs.size()) + (one ? " value is" : " values are") +
                           " out of range: kept and marked red (species values in the Species panel, tree, wind and "
                           "camera values in the Inspector). Until " + (one ? "it is" : "they are") +
                           " fixed, the scene runs the default instead (a species as the default species) and the "
                           "file cannot be saved.\n\n" + core::formatErrors(repairs);
  app.messages.status = "Opened " + path + " for repair: " + std::to_string(repairs.size()) +
                        (repairs.size() == 1 ? " value" : " values") + " out of range";
}

/// Clears a status message kStatusSeconds after it was last set (a new message starts its time again).
void expireStatus(Messages& m, double dt) {
  if (m.status != m.statusSeen) {
    m.statusSeen = m.status;
    m.statusAge = 0.0;
    return;
  }
  if (m.status.empty()) return;
  m.statusAge += std::max(dt, 0.0);
  if (m.statusAge >= kStatusSeconds) {
    m.status.clear();
    m.statusSeen.clear();
  }
}

}  // namespace

unsigned editorThreads() { return std::min(core::resolveThreadCount(0), 8u); }

bool initApp(App& app, std::string* error) {
  adoptDocument(app, newDocument());
  app.messages.status = "New forest";
  if (!app.renderer.init(error)) return false;
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string name = renderer ? renderer : "";
  app.view.quality.softwareRenderer = name.find("llvmpipe") != std::string::npos ||
                                      name.find("softpipe") != std::string::npos ||
                                      name.find("swrast") != std::string::npos ||
                                      name.find("Software") != std::string::npos;
  return true;
}

void useInteractiveDefaults(App& app) {
  ViewportLod& lod = app.view.lod;
  lod.enabled = true;
  lod.adaptive = true;
  lod.targetMs = app.view.quality.softwareRenderer ? 45.0f : 16.0f;  // software: the whole frame (adaptBudget)
  lod.triangleBudget = app.view.quality.softwareRenderer ? 120000 : 400000;
  if (app.view.quality.softwareRenderer) app.view.render.shadowMapSize = 1024;
}

void shutdownApp(App& app) {
  dropRecovery(app.autosave);  // a clean exit leaves no recovery file
  shutdownPresetBrowser(app);
  shutdownFileBrowser(app);
  app.exporting.reset();  // cancels and joins a background export: no file is left half made
  shutdownVariationGallery(app);
  app.opening.reset();  // cancels and joins a background open
  app.viewport.shutdown();
  app.renderer.shutdown();
}

void requestLeave(App& app, EditAction action) {
  if (isDirty(app.document)) {
    app.messages.confirmDiscard = std::move(action);
  } else {
    app.actions.push_back(std::move(action));
  }
}

bool openInApp(App& app, const std::string& path) {
  core::Expected<Document> doc = openDocument(path);
  if (!doc) {
    app.messages.modalTitle = "Could not open " + path;
    app.messages.modalText = core::formatErrors(doc.errors());
    app.messages.status = "Open failed: the current document is unchanged";
    return false;
  }
  adoptDocument(app, std::move(doc).value());
  app.messages.status = "Opened " + path;
  noteRecentFile(app.recent, path);
  announceRepairs(app, path);
  return true;
}

void startOpen(App& app, const std::string& path) {
  if (!app.backgroundOpen) {
    openInApp(app, path);
    return;
  }
  app.opening = std::make_unique<OpenJob>(path, app.view.viewportSize);
  app.messages.status = "Opening " + path;
}

void restoreRecovery(App& app, size_t i) {
  if (i >= app.autosave.offered.size()) return;
  Recovery r = std::move(app.autosave.offered[i]);
  app.autosave.offered.erase(app.autosave.offered.begin() + static_cast<std::ptrdiff_t>(i));
  adoptDocument(app, std::move(r.document));
  // The restored work is autosaved into the same file until it is saved or left.
  app.autosave.file = r.file;
  app.autosave.written = app.document.forest;
  app.messages.status = "Restored unsaved work of " + (r.documentPath.empty() ? std::string("an untitled forest") : r.documentPath);
}

void discardRecovery(App& app, size_t i) {
  if (i >= app.autosave.offered.size()) return;
  std::error_code ec;
  std::filesystem::remove(app.autosave.offered[i].file, ec);
  app.autosave.offered.erase(app.autosave.offered.begin() + static_cast<std::ptrdiff_t>(i));
}

std::string windowTitle(const App& app) {
  const std::string name =
      app.document.path.empty() ? std::string("untitled") : std::filesystem::path(app.document.path).filename().string();
  return "Seedwood - " + name + (isDirty(app.document) ? " *" : "");
}

bool finishOpen(App& app) {
  if (!app.opening || !app.opening->done()) return false;
  const std::unique_ptr<OpenJob> job = std::move(app.opening);
  if (std::optional<Document>& doc = job->document()) {
    adoptDocument(app, std::move(*doc), std::make_unique<SceneCache>(std::move(job->scene())));
    app.messages.status = "Opened " + job->path();
    noteRecentFile(app.recent, job->path());
    announceRepairs(app, job->path());
  } else if (!job->error().empty()) {
    app.messages.modalTitle = "Could not open " + job->path();
    app.messages.modalText = job->error();
    app.messages.status = "Open failed: the current document is unchanged";
  } else {
    app.messages.status = "Open cancelled: the current document is unchanged";
  }
  return true;
}

namespace {

void openSaveDialog(App& app, const std::string& path, bool asForest) {
  app.view.fileDialog.asForest = asForest;
  openFileBrowser(app, FileBrowserPurpose::Save, path);  // app/file_browser.h
}

/// "presets/species/oak.json" -> "presets/species/oak.forest.json": where a species document turned forest goes.
std::string forestPathFor(const std::string& speciesPath) {
  if (speciesPath.empty()) return "untitled.forest.json";
  std::filesystem::path p(speciesPath);
  return (p.parent_path() / (p.stem().string() + ".forest.json")).string();
}

}  // namespace

bool saveFromApp(App& app, const std::string& path, const SaveRequest& request) {
  const std::string target = path.empty() ? app.document.path : path;
  app.messages.savePrompt.reset();
  if (target.empty()) {
    openSaveDialog(app, "untitled.forest.json", false);
    return false;
  }
  commitEdit(app);
  const core::DocumentKind kind = request.kind.value_or(app.document.kind);
  SavePlan plan = planSave(app.document, target, kind);
  const bool askDrops = kind == core::DocumentKind::Species && !plan.dropped.empty() && !request.dropExtras;
  const bool askShared = kind == core::DocumentKind::Forest && !plan.shared.empty() && !request.shared;
  if (askDrops || askShared) {
    app.messages.savePrompt = SavePrompt{target, request, std::move(plan), askDrops};
    app.messages.status = "Save: waiting for an answer";
    return false;
  }
  SaveOptions options;
  options.kind = kind;
  options.dropExtras = request.dropExtras;
  options.shared = request.shared.value_or(SharedSpeciesPolicy::Overwrite);
  std::string error;
  if (!saveDocument(app.document, target, options, &error)) {
    app.messages.modalTitle = "Could not save " + target;
    app.messages.modalText = error;
    app.messages.status = "Save failed";
    app.messages.afterSave.reset();
    return false;
  }
  // Saving may rebase species paths: that is not an undoable edit, so it becomes the committed state.
  app.history.current = app.document.forest;
  app.messages.status = "Saved " + target;
  noteRecentFile(app.recent, target);
  if (app.messages.afterSave) {
    app.actions.push_back(*app.messages.afterSave);
    app.messages.afterSave.reset();
  }
  return true;
}

void answerLeavePrompt(App& app, LeaveAnswer answer) {
  Messages& m = app.messages;
  if (!m.confirmDiscard) return;
  const EditAction leave = *m.confirmDiscard;
  m.confirmDiscard.reset();
  switch (answer) {
    case LeaveAnswer::SaveFirst:
      // The New / Open / Quit resumes once the save succeeded, after any question or file dialog it needs.
      m.afterSave = leave;
      app.actions.push_back({EditAction::Kind::Save, 0, 0, {}});
      break;
    case LeaveAnswer::Discard: app.actions.push_back(leave); break;
    case LeaveAnswer::Cancel: break;
  }
}

void answerSavePrompt(App& app, SaveAnswer answer) {
  if (!app.messages.savePrompt) return;
  SavePrompt prompt = std::move(*app.messages.savePrompt);
  app.messages.savePrompt.reset();
  SaveRequest r = prompt.request;
  switch (answer) {
    case SaveAnswer::SaveAsForest:
      openSaveDialog(app, forestPathFor(app.document.path), true);
      return;
    case SaveAnswer::DropExtras: r.dropExtras = true; break;
    case SaveAnswer::OverwriteShared: r.shared = SharedSpeciesPolicy::Overwrite; break;
    case SaveAnswer::CopyShared: r.shared = SharedSpeciesPolicy::Copy; break;
    case SaveAnswer::Cancel:
      app.messages.afterSave.reset();
      app.messages.status = "Save cancelled";
      return;
  }
  saveFromApp(app, prompt.path, r);
}

void commitEdit(App& app) { commitHistory(app.history, app.document.forest); }

void undoEdit(App& app) {
  if (app.view.grab.active) endGrab(app);
  if (undoHistory(app.history, app.document.forest)) app.messages.status = "Undo";
  clampSelection(app);
}

void redoEdit(App& app) {
  if (app.view.grab.active) endGrab(app);
  if (redoHistory(app.history, app.document.forest)) app.messages.status = "Redo";
  clampSelection(app);
}

bool beginGrab(App& app, glm::vec2 px) {
  const core::Ray ray = core::cameraRay(app.view.camera, px.x, px.y, app.view.viewportSize.x, app.view.viewportSize.y);
  const std::optional<core::PickHit> hit = core::pickBranch(app.scene.forest, ray);
  if (!hit) return false;
  if (!app.scene.forest.grab(hit->tree, hit->branch, hit->point)) return false;
  GrabGesture& g = app.view.grab;
  g.active = true;
  g.tree = hit->tree;
  g.branch = hit->branch;
  g.anchor = hit->point;
  g.planeNormal = -ray.direction;
  g.target = hit->point;
  if (hit->tree.value < app.document.forest.trees.size()) {
    app.selection = {Selection::Kind::Tree, hit->tree.value, app.document.forest.trees[hit->tree.value].species};
  }
  app.messages.status = "Grabbed branch " + std::to_string(hit->branch) + " of tree " + std::to_string(hit->tree.value);
  return true;
}

void dragGrab(App& app, glm::vec2 px) {
  if (!app.view.grab.active) return;
  app.view.grab.target = grabPlanePoint(app, px);
  app.scene.forest.moveGrab(app.view.grab.target);
}

bool projectToScreen(const App& app, glm::vec3 p, glm::vec2& out) {
  const glm::vec2 size = app.view.viewportSize;
  const glm::mat4 viewProj = core::cameraProjection(app.view.camera, size.x / size.y) * core::cameraView(app.view.camera);
  const glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
  if (clip.w <= 1e-6f) return false;
  const glm::vec2 ndc{clip.x / clip.w, clip.y / clip.w};
  out = app.view.viewportOrigin + glm::vec2((ndc.x * 0.5f + 0.5f) * size.x, (0.5f - ndc.y * 0.5f) * size.y);
  return true;
}

void endGrab(App& app) {
  if (!app.view.grab.active) return;
  app.scene.forest.release();
  app.view.grab.active = false;
  app.messages.status = "Released: the tree settles back to its procedural motion";
}

void runAppFrame(App& app, double realDt) {
  // 0. The true frame time: wall clock between frame starts.
  const double start = nowSeconds();
  if (app.stats.lastStart >= 0.0) {
    app.stats.frameMs = (start - app.stats.lastStart) * 1000.0;
    app.stats.shownMs = app.stats.shownMs <= 0.0 ? app.stats.frameMs : 0.9 * app.stats.shownMs + 0.1 * app.stats.frameMs;
  }
  app.stats.lastStart = start;
  expireStatus(app.messages, realDt);
  finishOpen(app);
  finishExport(app);  // app/export_job.h
  useJobSystem(app.scene, app.jobs.get());
  const core::Camera cameraBefore = app.view.camera;

  // 1. Panels draw and edit values in place (registering their items for scripts); structural edits are queued.
  beginItemFrame();
  const ImGuiIO& io = ImGui::GetIO();
  const PanelLayout layout = computeLayout(io.DisplaySize, app.view.panels, app.view.sizes, currentLayoutMetrics());
  widgets::EditResult edits;
  drawMainMenu(app);
  if (app.view.panels.outliner) edits |= drawOutliner(app, layout);
  if (app.view.panels.species) edits |= drawSpeciesWindow(app, layout);
  edits |= drawVariationGallery(app);  // app/variation_gallery.h
  drawPresetBrowser(app);              // app/preset_browser.h
  drawPlotsWindow(app);                // app/plots_window.h
  if (app.view.panels.inspector) edits |= drawInspector(app, layout);
  drawViewport(app, layout);
  if (app.view.panels.map) edits |= drawMap(app, layout);
  if (app.view.panels.timeline) drawTimeline(app, layout);
  if (app.view.panels.renderSettings) drawRenderSettings(app);
  drawStatusBar(app, layout);
  drawSplitters(app, layout);
  drawFileBrowser(app);  // app/file_browser.h: after the panels, so none appears behind its modal
  drawMessageModal(app);

  // 2. Structural edits, after every panel has drawn.
  EditQueue queued;
  queued.swap(app.actions);
  for (const EditAction& a : queued) {
    applyAction(app, a);
    // A failed open or save, or a save waiting for an answer, cancels what was queued after it.
    if (!app.messages.modalTitle.empty() || app.messages.savePrompt) break;
  }
  applyAuthoringEdits(app);
  clampSelection(app);
  refuseEditsOverMemoryLimit(app);

  // 3. One history step per finished gesture.
  if (edits.committed || app.pendingCommit) commitEdit(app);
  app.pendingCommit = false;

  // 4. The scene cache updates what changed, then animates.
  double dt = advanceClock(app.clock, realDt);
  const bool physicsLive = app.view.grab.active || app.scene.forest.physicalStore().size() > 0;
  if (dt == 0.0 && physicsLive) {  // paused: a held or settling tree still moves
    dt = std::clamp(realDt, 0.0, 0.1);
    app.clock.time += dt;
  }
  app.scene.settings = app.view.physics;  // what a Forest rebuilt below starts with
  if (app.clock.time < app.scene.lastTime && physicsLive) {
    // Time went back (loop, scrub): physics state only runs forwards, so start the forest afresh.
    endGrab(app);
    rebuildScene(app.scene, runnableForest(app));
    dt = 0.0;
  }
  syncScene(app.scene, runnableForest(app));
  if (!(app.scene.forest.settings() == app.view.physics)) app.scene.forest.settings() = app.view.physics;
  if (app.view.grab.active && app.scene.forest.grabbedTree() != std::optional<core::TreeId>(app.view.grab.tree)) {
    app.view.grab.active = false;  // the tree was regenerated by an edit: its grab is gone
  }
  adaptBudget(app);
  const size_t lodBudget = app.view.lod.enabled ? static_cast<size_t>(std::max(app.view.lod.triangleBudget, 1000)) : 0;
  const double animateStart = nowSeconds();
  animateScene(app.scene, app.clock.time, dt, app.view.camera, app.view.detail, lodBudget, app.view.viewportSize,
               app.view.lod.gpuPath);
  app.stats.updateMs = app.scene.updateMs;
  app.stats.meshMs = std::max(0.0, (nowSeconds() - animateStart) * 1000.0 - app.scene.updateMs);
  keepShownTreesResident(app);
  buildSceneLines(app.document.forest, app.scene.forest, app.scene.crowns, app.selection, app.view, app.clock.time,
                  app.scene.lines);

  // 5. The viewport image for this frame's ImGui draw data (cheap on a software renderer while things move).
  const bool moving = dt > 0.0 || physicsLive || app.view.grab.active || !(app.view.camera == cameraBefore);
  const double viewportStart = nowSeconds();
  renderViewport(app, moving);
  if (app.stats.finishGl) glFinish();
  app.stats.viewportMs = (nowSeconds() - viewportStart) * 1000.0;

  // 6. Unsaved work goes to the recovery file every interval of changes.
  autosaveTick(app.autosave, app.document, nowSeconds());
}

}  // namespace seedwood::editor

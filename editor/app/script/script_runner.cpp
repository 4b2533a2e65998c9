#include "app/script/script_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "app/script/document_json.h"
#include "app/script/item_registry.h"
#include "forest/picking.h"

namespace seedwood::editor {
namespace {

std::string selectionText(const Selection& s) {
  switch (s.kind) {
    case Selection::Kind::Tree: return "tree:" + std::to_string(s.index);
    case Selection::Kind::Wind: return "wind:" + std::to_string(s.index);
    case Selection::Kind::Species: return "species:" + std::to_string(s.index);
    case Selection::Kind::GlobalWind: return "global";
    case Selection::Kind::None: break;
  }
  return "none";
}

/// "tree:3" → the selection, checked against the document. False with `*error` if it names nothing.
bool parseSelection(const std::string& text, const App& app, Selection& out, std::string* error) {
  const core::ForestDesc& f = app.document.forest;
  if (text == "none") {
    out = {Selection::Kind::None, 0, app.selection.species};
    return true;
  }
  if (text == "global") {
    out = {Selection::Kind::GlobalWind, 0, app.selection.species};
    return true;
  }
  const size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  char* end = nullptr;
  const unsigned long index = colon == std::string::npos ? 0 : std::strtoul(text.c_str() + colon + 1, &end, 10);
  const bool number = colon != std::string::npos && end != nullptr && *end == '\0' && end != text.c_str() + colon + 1;
  const size_t count = kind == "tree" ? f.trees.size() : kind == "wind" ? f.winds.size() : kind == "species" ? f.species.size() : 0;
  if (!number || index >= count) {
    *error = "expected tree:N, wind:N, species:N (N below the document's count), global or none, got \"" + text + "\"";
    return false;
  }
  const auto i = static_cast<uint32_t>(index);
  if (kind == "tree") out = {Selection::Kind::Tree, i, f.trees[i].species};
  if (kind == "wind") out = {Selection::Kind::Wind, i, app.selection.species};
  if (kind == "species") out = {Selection::Kind::Species, i, i};
  return true;
}

/// Whether `got` compares with `want` as `how` says ("equals", "above", "below", "contains").
bool compareValue(const core::Json& got, const std::string& how, const core::Json& want) {
  if (how == "above" || how == "below") {
    if (!got.is_number()) return false;
    return how == "above" ? got.get<double>() > want.get<double>() : got.get<double>() < want.get<double>();
  }
  if (how == "contains") return got.is_string() && got.get<std::string>().find(want.get<std::string>()) != std::string::npos;
  if (got.is_number() && want.is_number()) {
    const double x = got.get<double>(), y = want.get<double>();
    return x == y || std::abs(x - y) <= 1e-6 * std::max(1.0, std::abs(y));
  }
  return got == want;
}

/// The value at `pointer` in the document or (for "/editor/...") the editor state; false if absent.
bool lookup(const App& app, const std::string& pointer, core::Json& out, std::string* error) {
  const bool editor = pointer.rfind("/editor", 0) == 0 && (pointer.size() == 7 || pointer[7] == '/');
  const core::Json root = editor ? core::Json{{"editor", editorStateJson(app)}} : documentJson(app.document.forest);
  try {
    const core::Json::json_pointer p(pointer);
    if (!root.contains(p)) {
      *error = "no value at " + pointer;
      return false;
    }
    out = root.at(p);
    return true;
  } catch (const std::exception& e) {
    *error = "bad JSON pointer \"" + pointer + "\": " + e.what();
    return false;
  }
}

/// Sets a view value addressed by "/editor/...": playing, time, tool, lod.
bool setEditorValue(App& app, const std::string& pointer, const core::Json& v, std::string* error) {
  if (pointer == "/editor/playing" && v.is_boolean()) {
    app.clock.playing = v.get<bool>();
  } else if (pointer == "/editor/time" && v.is_number()) {
    app.clock.time = std::max(0.0, v.get<double>());
  } else if (pointer == "/editor/tool" && v.is_string() && (v == "select" || v == "grab")) {
    app.view.tool = v == "grab" ? ViewportTool::Grab : ViewportTool::Select;
  } else if (pointer == "/editor/lod" && v.is_boolean()) {
    app.view.lod.enabled = v.get<bool>();
  } else {
    *error = "settable editor values are /editor/playing (bool), /editor/time (s), /editor/tool (\"select\" or "
             "\"grab\") and /editor/lod (bool); got " + pointer + " = " + v.dump();
    return false;
  }
  return true;
}

}  // namespace

bool branchScreenPoint(const App& app, int tree, glm::vec2& out) {
  const glm::vec2 size = app.view.viewportSize;
  float best = 1e30f;
  for (int y = 1; y < 90; ++y) {
    for (int x = 1; x < 120; ++x) {
      const glm::vec2 screen = glm::floor(app.view.viewportOrigin + size * glm::vec2(x / 120.0f, y / 90.0f));
      const glm::vec2 px = screen - app.view.viewportOrigin;
      const auto hit = core::pickBranch(app.scene.forest, core::cameraRay(app.view.camera, px.x, px.y, size.x, size.y));
      if (!hit || (tree >= 0 && hit->tree.value != static_cast<uint32_t>(tree))) continue;
      const int depth = app.scene.forest.skeleton(hit->tree).branches[hit->branch].depth;
      // Depth-2 branches first: supple enough to bend visibly under the grab spring.
      const float d = glm::length(px - 0.5f * size) + (depth == 2 ? 0.0f : size.x);
      if (depth >= 1 && depth <= 2 && d < best) {
        best = d;
        out = screen;
      }
    }
  }
  return best < 1e30f;
}

core::Json editorStateJson(const App& app) {
  size_t problems = 0;
  for (const auto& p : app.scene.problems) problems += p.size();
  const Messages& m = app.messages;
  core::Json j = core::Json::object();
  j["path"] = app.document.path;
  j["kind"] = app.document.kind == core::DocumentKind::Species ? "species" : "forest";
  j["dirty"] = isDirty(app.document);
  j["selection"] = selectionText(app.selection);
  j["grab"] = app.view.grab.active;
  j["physicalRecords"] = app.scene.forest.physicalStore().size();
  j["trees"] = app.scene.forest.treeCount();
  j["triangles"] = app.scene.triangles;
  j["undoSteps"] = app.history.undo.size();
  j["status"] = m.status;
  j["modal"] = m.modalTitle;
  j["prompt"] = m.savePrompt ? (m.savePrompt->aboutDrops ? "drops" : "shared") : m.confirmDiscard ? "unsaved" : "";
  j["problems"] = problems;
  j["time"] = app.clock.time;
  j["playing"] = app.clock.playing;
  j["tool"] = app.view.tool == ViewportTool::Grab ? "grab" : "select";
  j["lod"] = app.view.lod.enabled;
  j["repairs"] = app.document.repairs.size();
  const FileDialog& d = app.view.fileDialog;  // app/file_browser.h
  j["browser"] = d.open ? d.folder : std::string();
  j["browserPath"] = d.open ? d.path : std::string();
  j["browserEntries"] = d.open ? d.entries.size() : 0;
  j["exporting"] = app.exporting != nullptr;  // app/export_job.h
  j["exportProgress"] = app.exporting ? static_cast<double>(app.exporting->progress()) : 0.0;
  return j;
}

ScriptRunner::ScriptRunner(std::vector<ScriptStep> steps, std::string name)
    : steps_(std::move(steps)), name_(std::move(name)) {}

void ScriptRunner::next() {
  ++index_;
  phase_ = 0;
  waited_ = 0;
  found_ = false;
  hovered_ = false;
  injected_ = false;
  shotDone_ = false;
}

void ScriptRunner::fail(const std::string& what) {
  failed_ = true;
  const std::string step = index_ < steps_.size() ? " " + steps_[index_].source : "";
  error_ = name_ + ": step " + std::to_string(index_) + step + ": " + what;
}

void ScriptRunner::injectInput(ImGuiIO& io) {
  if (keyUp_ >= 0 && keyUp_ < 512) io.KeysDown[keyUp_] = false;
  keyUp_ = -1;
  if (keyDown_ >= 0) {
    keyUp_ = keyDown_;
    keyDown_ = -1;
  }
  if (done()) return;
  held_ = KeyChord{};
  float wheel = 0.0f;
  injected_ = true;
  if (index_ < steps_.size()) {
    const ScriptStep& s = steps_[index_];
    switch (s.kind) {
      case ScriptStep::Kind::Key:
        if (phase_ == 0) {
          held_ = s.chord;
          keyDown_ = s.chord.key;
          if (keyDown_ < 512) io.KeysDown[keyDown_] = true;
        }
        break;
      case ScriptStep::Kind::Type:
        io.AddInputCharactersUTF8(s.text.c_str());
        break;
      case ScriptStep::Kind::Click:
      case ScriptStep::Kind::Drag: {
        held_ = s.chord;
        if (phase_ == 0) {
          if (s.text.rfind("branch", 0) != 0) {  // a scene target was resolved by afterFrame
            const RegisteredItem* item = findItem(s.text);
            found_ = item != nullptr;
            if (found_) start_ = glm::floor(item->center());  // whole pixels, as a real mouse gives
          }
          if (!found_) break;
          hovered_ = true;
          mouse_ = start_;
          mouseSet_ = true;
        } else if (phase_ == 1) {
          buttons_[s.button] = true;
        } else if (s.kind == ScriptStep::Kind::Click || phase_ >= s.frames + 2) {
          buttons_[s.button] = false;
        } else {
          const float u = static_cast<float>(phase_ - 1) / static_cast<float>(s.frames);
          mouse_ = glm::floor(start_ + u * s.delta);
        }
        break;
      }
      case ScriptStep::Kind::MouseDown:
      case ScriptStep::Kind::MouseMove:
      case ScriptStep::Kind::MouseUp:
        held_ = s.chord;
        mouse_ = s.point;
        mouseSet_ = true;
        if (s.kind == ScriptStep::Kind::MouseDown) buttons_[s.button] = true;
        if (s.kind == ScriptStep::Kind::MouseUp) buttons_[s.button] = false;
        break;
      case ScriptStep::Kind::Wheel: wheel = s.wheel; break;
      default: break;
    }
  }
  if (mouseSet_) io.MousePos = ImVec2(mouse_.x, mouse_.y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = buttons_[b];
  io.MouseWheel = wheel;
  io.KeyCtrl = held_.ctrl;
  io.KeyShift = held_.shift;
  io.KeyAlt = held_.alt;
  io.KeySuper = held_.super;
}

const std::string& ScriptRunner::screenshotRequest() const {
  static const std::string kNone;
  if (done() || index_ >= steps_.size() || shotDone_) return kNone;
  const ScriptStep& s = steps_[index_];
  return s.kind == ScriptStep::Kind::Screenshot && phase_ > 0 ? s.text : kNone;
}

bool ScriptRunner::resolveSceneTarget(const App& app, const ScriptStep& s) {
  if (s.text.rfind("branch", 0) != 0) return false;
  int tree = -1;
  if (s.text.size() > 7 && s.text[6] == ':') tree = std::atoi(s.text.c_str() + 7);
  found_ = branchScreenPoint(app, tree, start_);
  return true;
}

void ScriptRunner::screenshotWritten(bool ok, const std::string& error) {
  shotDone_ = true;
  shotError_ = ok ? std::string() : error;
}

bool ScriptRunner::runAppStep(App& app, const ScriptStep& s) {
  std::string error;
  switch (s.kind) {
    case ScriptStep::Kind::Select: {
      Selection sel;
      if (!parseSelection(s.text, app, sel, &error)) {
        fail(error);
        return false;
      }
      app.selection = sel;
      next();
      return true;
    }
    case ScriptStep::Kind::Set: {
      if (s.text.rfind("/editor/", 0) == 0) {
        if (!setEditorValue(app, s.text, s.value, &error)) fail(error); else next();
        return false;
      }
      core::Json doc = documentJson(app.document.forest);
      try {
        const core::Json::json_pointer p(s.text);
        if (!doc.contains(p)) {
          fail("no value at " + s.text + " in the document");
          return false;
        }
        doc[p] = s.value;
      } catch (const std::exception& e) {
        fail("bad JSON pointer \"" + s.text + "\": " + e.what());
        return false;
      }
      if (!applyDocumentJson(doc, app.document.forest, &error)) {
        fail("cannot set " + s.text + " to " + s.value.dump() + ": " + error);
        return false;
      }
      app.pendingCommit = true;  // the panels' path: edited in place, one history step at the next frame
      next();
      return false;              // one frame per set, so each is its own undo step
    }
    case ScriptStep::Kind::Expect: {
      core::Json got;
      const std::string wanted = "expected " + s.text + (s.compare == "equals" ? " =" : " " + s.compare) + " " + s.value.dump();
      if (!lookup(app, s.text, got, &error)) {
        fail(wanted + ", but " + error);
        return false;
      }
      if (!compareValue(got, s.compare, s.value)) {
        fail(wanted + ", got " + got.dump());
        return false;
      }
      next();
      return true;
    }
    case ScriptStep::Kind::Open:
      if (!openInApp(app, s.text)) {
        fail("open failed: " + app.messages.modalText);
        return false;
      }
      next();
      return false;
    default: return false;
  }
}

void ScriptRunner::afterFrame(App& app) {
  if (done()) return;
  for (;;) {
    if (index_ >= steps_.size()) {
      finished_ = true;  // a script that ends without quit quits
      app.quit = true;
      return;
    }
    const ScriptStep& s = steps_[index_];
    const bool appStep = s.kind == ScriptStep::Kind::Select || s.kind == ScriptStep::Kind::Set ||
                         s.kind == ScriptStep::Kind::Expect || s.kind == ScriptStep::Kind::Open ||
                         s.kind == ScriptStep::Kind::Save || s.kind == ScriptStep::Kind::Screenshot ||
                         s.kind == ScriptStep::Kind::Quit;
    if ((s.kind == ScriptStep::Kind::Click || s.kind == ScriptStep::Kind::Drag) && phase_ == 0 && !hovered_) {
      (void)resolveSceneTarget(app, s);  // "branch:N" is found in the scene as it was drawn
    }
    // Input steps (and waits) start with the next frame's input, not in the frame that finished the last step.
    if (!appStep && !injected_ && !(s.kind == ScriptStep::Kind::WaitFrames && s.frames == 0)) return;
    switch (s.kind) {
      case ScriptStep::Kind::WaitFrames:
        if (phase_++ >= s.frames - 1 || s.frames == 0) next();
        if (s.frames == 0) continue;
        return;
      case ScriptStep::Kind::Key:
        // Pressed, held, released: a frame with the key up ends the step, so the same key pressed by the
        // next step is a new press (two {"key": "down"} steps move twice).
        if (++phase_ >= 3) next();
        return;
      case ScriptStep::Kind::Type:
      case ScriptStep::Kind::MouseDown:
      case ScriptStep::Kind::MouseMove:
      case ScriptStep::Kind::MouseUp:
      case ScriptStep::Kind::Wheel:
        next();
        return;
      case ScriptStep::Kind::Click:
      case ScriptStep::Kind::Drag: {
        if (phase_ == 0 && !hovered_) {
          if (++waited_ > kScriptWidgetWaitFrames) {
            std::string names;
            for (const RegisteredItem& it : registeredItems()) names += (names.empty() ? "" : ", ") + it.label;
            if (s.text.rfind("branch", 0) == 0) {
              fail("no branch of " + s.text + " visible in the viewport");
              return;
            }
            fail("widget \"" + s.text + "\" not found (registered now: " + names + ")");
          }
          return;
        }
        const int total = s.kind == ScriptStep::Kind::Click ? 3 : s.frames + 3;
        if (++phase_ >= total) next();
        return;
      }
      case ScriptStep::Kind::Save:
        if (phase_ == 0) {
          const std::string path = s.value.is_null() && !s.text.empty() ? s.text : std::string();
          app.actions.push_back({path.empty() ? EditAction::Kind::Save : EditAction::Kind::SaveAs, 0, 0, path});
          ++phase_;
          return;
        }
        if (app.messages.modalTitle.rfind("Could not save", 0) == 0) {
          fail(app.messages.modalTitle + ": " + app.messages.modalText);
          return;
        }
        next();
        return;
      case ScriptStep::Kind::Screenshot:
        if (phase_ == 0) {  // the host writes the next frame it draws
          ++phase_;
          return;
        }
        if (!shotDone_) {
          fail("the host did not write the screenshot");
          return;
        }
        if (!shotError_.empty()) {
          fail("screenshot failed: " + shotError_);
          return;
        }
        next();
        return;
      case ScriptStep::Kind::Quit:
        app.quit = true;
        finished_ = true;
        next();
        return;
      default:
        if (!runAppStep(app, s)) return;
        continue;
    }
  }
}

}  // namespace seedwood::editor

#pragma once
/// File > New species: from the table's defaults, or from a shipped preset (an embedded copy).
#include "app/app.h"

namespace seedwood::editor {

/// The "New species" submenu; queues AuthoringEdit::NewSpecies or SpeciesFromFile.
void drawNewSpeciesMenu(App& app);

}  // namespace seedwood::editor

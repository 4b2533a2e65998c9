#include "widgets/edit_result.h"

#include <imgui.h>

namespace seedwood::widgets {

EditResult lastItemResult(bool changed) { return EditResult{changed, ImGui::IsItemDeactivatedAfterEdit()}; }

}  // namespace seedwood::widgets

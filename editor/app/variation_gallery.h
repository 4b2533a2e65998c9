#pragma once
/// The variation gallery (View > Variation gallery): a 4 x 4 grid of the selected species drawn with
/// different seeds (the curated ones first, starred), or with the same seed and one parameter stepped
/// across its soft range. Thumbnails are rendered offscreen (app/thumbnail_renderer.h), at most
/// GalleryState::rendersPerFrame a frame, and redrawn whenever the species changes; the old picture stays
/// until its replacement is ready. Clicking a seed gives it to the selected tree (AuthoringEdit::UseSeed),
/// its star adds it to or removes it from the species' curated seed list; clicking a parameter step sets
/// that value. Each is one undo step.
#include "app/app.h"
#include "widgets/edit_result.h"

namespace seedwood::editor {

/// Cells in the grid.
inline constexpr int kGalleryColumns = 4;
inline constexpr int kGalleryCells = 16;

/// The seeds the gallery shows for `species` on page `page`: its curated seeds, then fresh ones in
/// [1, 999999] drawn from the page (so they take at most 3 bytes in the curated list). Pure.
[[nodiscard]] std::vector<uint32_t> gallerySeeds(const core::SpeciesParams& species, uint32_t page);

/// The gallery window, when GalleryState::open. Between ImGui::NewFrame and Render, with the GL context current.
widgets::EditResult drawVariationGallery(App& app);
/// Frees the thumbnails' GL objects; the context must be current.
void shutdownVariationGallery(App& app);

}  // namespace seedwood::editor

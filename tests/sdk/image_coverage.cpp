// Compares what two renderers cover: `seedwood render` draws sky, ground and shading of its own, the
// example draws a flat sky colour, so pixel colours differ; the pixels the forest covers must not.
//   image_coverage REF.png REF_BACKGROUND.png EXAMPLE.png R G B MIN_IOU
// REF's forest pixels differ from REF_BACKGROUND (the same render without trees); EXAMPLE's differ from
// its clear colour (R, G, B). Prints the intersection over union of the two masks; exit 1 below MIN_IOU.
#include <cstdio>
#include <cstdlib>

#include <stb/stb_image.h>

namespace {

/// True when a channel differs by more than `tolerance`. The two reference renders are the same but for
/// the trees (same ground, sky and fog), so a small tolerance finds light leaves over green ground too; the
/// example's sky is flat, so anything but it is forest.
bool differs(const unsigned char* a, const unsigned char* b, int tolerance) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(int(a[c]) - int(b[c])) > tolerance) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) return 2;
  int w[3], h[3], n;
  unsigned char* img[3];
  for (int i = 0; i < 3; ++i) {
    img[i] = stbi_load(argv[1 + i], &w[i], &h[i], &n, 4);
    if (img[i] == nullptr) {
      std::fprintf(stderr, "cannot read %s\n", argv[1 + i]);
      return 2;
    }
  }
  if (w[0] != w[1] || w[0] != w[2] || h[0] != h[1] || h[0] != h[2]) {
    std::fprintf(stderr, "sizes differ\n");
    return 2;
  }
  const unsigned char sky[3] = {static_cast<unsigned char>(std::atoi(argv[4])), static_cast<unsigned char>(std::atoi(argv[5])),
                                static_cast<unsigned char>(std::atoi(argv[6]))};
  long both = 0, either = 0;
  for (long p = 0; p < long(w[0]) * h[0]; ++p) {
    const bool ref = differs(img[0] + 4 * p, img[1] + 4 * p, 4);
    const bool ex = differs(img[2] + 4 * p, sky, 24);
    both += ref && ex;
    either += ref || ex;
  }
  const double iou = either > 0 ? double(both) / double(either) : 0.0;
  std::printf("coverage IoU %.3f (%ld of %ld pixels)\n", iou, both, either);
  for (unsigned char* i : img) stbi_image_free(i);
  return iou >= std::atof(argv[7]) ? 0 : 1;
}

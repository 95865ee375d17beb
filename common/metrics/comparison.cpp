#include "common/metrics/comparison.h"

#include "common/image/channels.h"
#include "common/metrics/pixel_mask.h"
#include "common/metrics/rmse.h"
#include "common/util/error.h"

namespace duo {

Comparison compare_images(const Image& reference, const Image& test) {
  if (reference.width() != test.width() || reference.height() != test.height())
    throw InputError("images differ in size: " + std::to_string(reference.width()) + "x" +
                     std::to_string(reference.height()) + " vs " + std::to_string(test.width()) + "x" +
                     std::to_string(test.height()));
  Comparison c;
  c.width = reference.width();
  c.height = reference.height();
  c.beauty_rmse = rmse(reference, test, channels::beauty);
  c.beauty_psnr = psnr(reference, test, channels::beauty);

  const int ir = reference.channel(channels::objectid), it = test.channel(channels::objectid);
  std::size_t agree = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) agree += reference.at(x, y, ir) == test.at(x, y, it);
  c.objectid_agreement = double(agree) / (double(c.width) * c.height);

  const PixelMask same = same_object_mask(reference, test);
  const std::string prefix = channels::visibility("");
  for (const std::string& name : reference.channels()) {
    if (name.rfind(prefix, 0) != 0 || !test.has_channel(name)) continue;
    const int vr = reference.channel(name), vt = test.channel(name);
    ShadowComparison s{name.substr(prefix.size()), 0.0, 0};
    std::size_t differ = 0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        if (!same[std::size_t(y) * c.width + x]) continue;
        ++s.pixels;
        differ += (reference.at(x, y, vr) >= 0.5f) != (test.at(x, y, vt) >= 0.5f);
      }
    s.visibility_disagreement = s.pixels ? double(differ) / double(s.pixels) : 0.0;
    c.shadows.push_back(s);
  }
  return c;
}

}  // namespace duo

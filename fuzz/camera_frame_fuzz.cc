// libFuzzer target for the camera feed's datagrams (robots/camera/frame_codec.h): the legacy
// decoder, the binary (v1) decoder without a key and with one, and the receiver's processing
// (ordering, staleness, authenticity) with and without a key. Properties checked on every input:
// decoders end in a frame or a FrameError (never a crash or sanitizer report); a datagram taken
// under the key is authenticated and reads the same without the key; a binary frame re-encoded
// reads back to the same bytes; a receiver with a key takes no datagram the key did not sign.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "robots/camera/feed_receiver.h"
#include "robots/camera/frame_codec.h"
#include "robots/sim/clock.h"

namespace camera = coral::robots::camera;

namespace {

void check(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "property violated: %s\n", what);
    std::abort();
  }
}

// The key of fuzz/make_seeds.py's signed seeds.
const camera::CameraKey& fuzz_key() {
  static const camera::CameraKey key("coral fuzz camera key, 32 bytes");
  return key;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  std::span<const std::uint8_t> d(data, size);
  try {
    camera::decode_legacy(d);
  } catch (const camera::FrameError&) {
  }
  std::optional<camera::CameraFrame> plain;
  try {
    plain = camera::decode_binary(d);
    camera::Bytes again = camera::encode_binary(*plain);
    check(camera::encode_binary(camera::decode_binary(again)) == again, "binary round trip");
  } catch (const camera::FrameError&) {
  }
  try {
    camera::CameraFrame keyed = camera::decode_binary(d, &fuzz_key());
    check(size > 5 && (data[5] & camera::kFlagAuthenticated), "taken under the key unsigned");
    check(plain && camera::encode_binary(*plain) == camera::encode_binary(keyed),
          "reads differently with and without the key");
  } catch (const camera::FrameError&) {
  }
  // The receivers: a virtual clock that moves on with every input, so staleness is exercised.
  static coral::robots::sim::VirtualClock clock;
  static camera::CameraFeedReceiver open_receiver(
      clock, {0, camera::FeedFormat::kAuto, coral::robots::sim::milliseconds(250), std::nullopt});
  static camera::CameraFeedReceiver keyed_receiver(
      clock, {0, camera::FeedFormat::kAuto, coral::robots::sim::milliseconds(250), fuzz_key()});
  clock.advance(coral::robots::sim::milliseconds(1));
  open_receiver.process(d);
  const auto before = keyed_receiver.statistics().accepted;
  if (keyed_receiver.process(d)) {
    check(keyed_receiver.statistics().accepted == before + 1, "accepted not counted");
    check(size > 5 && (data[5] & camera::kFlagAuthenticated), "keyed receiver took an unsigned");
  }
  return 0;
}

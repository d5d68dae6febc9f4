// libFuzzer harness: the binary (COBS + CRC-16) stream decoder, host_sim/lib/frame_decoder.hpp.
// Invariants in decoder_harness.hpp.
#include "decoder_harness.hpp"
#include "host_sim/lib/frame_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::check_decoder<imu_sim::decode::BinaryFrameDecoder>(data, size);
}

#pragma once
// Shared body of the two UART stream decoder harnesses (binary frames, text lines). The input is
// decoded twice: in one piece, and in chunks whose sizes come from the input's own bytes.
// Invariants: no crash; the result does not depend on the chunking (same samples, same
// counters); one sample callback per counted frame; every quaternion component finite; every
// error counted comes with a `byte N: what` first problem.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "host_sim/lib/decode_types.hpp"

namespace fuzz {

struct DecodeRun {
    std::vector<imu_sim::decode::DecodedSample> samples;
    std::uint64_t messages = 0;
    imu_sim::decode::DecodeStats stats;
};

template <class Decoder>
DecodeRun decode_in_chunks(const std::uint8_t* data, std::size_t size, bool chunked) {
    DecodeRun run;
    imu_sim::decode::DecodeSinks sinks;
    sinks.sample = [&run](const imu_sim::decode::DecodedSample& s) { run.samples.push_back(s); };
    sinks.message = [&run](const std::string& /*m*/) { ++run.messages; };
    Decoder decoder{sinks};
    std::size_t i = 0;
    while (i < size) {
        const std::size_t n = chunked ? 1U + data[i] % 37U : size;
        const std::size_t take = n < size - i ? n : size - i;
        decoder.feed(data + i, take);
        i += take;
    }
    decoder.finish();
    run.stats = decoder.stats();
    return run;
}

inline bool same_sample(const imu_sim::decode::DecodedSample& a,
                        const imu_sim::decode::DecodedSample& b) {
    // Bit-identical decode expected (and NaN-safe).
    return std::memcmp(a.q.data(), b.q.data(), sizeof a.q) == 0 && a.sequence == b.sequence &&
           a.time_us == b.time_us && a.flags == b.flags;
}

template <class Decoder> int check_decoder(const std::uint8_t* data, std::size_t size) {
    const DecodeRun whole = decode_in_chunks<Decoder>(data, size, false);
    const DecodeRun parts = decode_in_chunks<Decoder>(data, size, true);
    const auto& s = whole.stats;
    FUZZ_CHECK(s.frames == whole.samples.size(), "frames counter != samples delivered");
    FUZZ_CHECK(s.messages == whole.messages, "messages counter != messages delivered");
    FUZZ_CHECK(s.garbage_bytes <= size, "more garbage bytes than input bytes");
    FUZZ_CHECK((s.crc_errors + s.malformed == 0) || !s.first_problem.empty(),
               "errors counted without a first problem");
    FUZZ_CHECK(s.first_problem.empty() || s.first_problem.compare(0, 5, "byte ") == 0,
               s.first_problem);
    for (const auto& x : whole.samples) {
        for (const double c : x.q) {
            FUZZ_CHECK(std::isfinite(c), "non-finite quaternion component decoded");
        }
    }
    FUZZ_CHECK(parts.samples.size() == whole.samples.size(), "chunking changed the sample count");
    for (std::size_t i = 0; i < whole.samples.size(); ++i) {
        FUZZ_CHECK(same_sample(whole.samples[i], parts.samples[i]), "chunking changed a sample");
    }
    const auto& p = parts.stats;
    FUZZ_CHECK(p.crc_errors == s.crc_errors && p.malformed == s.malformed &&
                   p.garbage_bytes == s.garbage_bytes && p.gaps == s.gaps &&
                   p.frames_lost == s.frames_lost && p.restarts == s.restarts &&
                   p.messages == s.messages && p.first_problem == s.first_problem,
               "chunking changed the counters");
    return 0;
}

} // namespace fuzz

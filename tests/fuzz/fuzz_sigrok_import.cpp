// libFuzzer harness: the sigrok-cli I2C text importer (host_sim/lib/import_sigrok.hpp).
// The first input byte chooses the address filter (0x80.. = none). Invariants: no crash; either
// a trace or an error naming `name:line: cause`; every warning names its line; every record has a
// 7-bit address and, with a filter, only that address or a malformed group.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "host_sim/lib/import_sigrok.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    imu_sim::SigrokImportOptions options;
    options.samplerate_hz = 1e6;
    if (size > 0) {
        if (data[0] < 0x80) {
            options.address = data[0];
        }
        ++data;
        --size;
    }
    const std::string text(reinterpret_cast<const char*>(data), size);
    const imu_sim::ImportResult r = imu_sim::import_sigrok_text(text, "fuzz.txt", options);
    if (!r.trace) {
        FUZZ_CHECK(!r.error.empty(), "no trace and no error");
        FUZZ_CHECK(r.error.compare(0, 9, "fuzz.txt:") == 0, r.error);
        return 0;
    }
    for (const std::string& w : r.warnings) {
        FUZZ_CHECK(fuzz::names_line_and_cause(w, "fuzz.txt"), w);
    }
    for (const auto& rec : r.trace->records) {
        FUZZ_CHECK(rec.address < 0x80, "address is not 7-bit");
        if (options.address && rec.status.is_ok() && rec.op != hal::host::TraceOp::Recover) {
            FUZZ_CHECK(rec.address == *options.address, "address filter not applied");
        }
    }
    return 0;
}

#pragma once
// Fake STM32 flash controllers for the host tests of hal/stm32/flash_region.hpp: the F4 flash
// interface (RM0383 §3.5, §3.8) and the F1 FPEC (PM0075 §2.3, §3), each over a memory array the
// driver reads and programs. What they model:
//   - KEYR: KEY1 then KEY2 clear LOCK; a wrong key locks until reset; keys while unlocked are
//     ignored. A locked FLASH_CR ignores writes but the one setting LOCK.
//   - BSY for `busy_reads` status reads per operation, or for ever (`stuck_busy`); the effect
//     lands when BSY clears. Sticky flags are cleared by writing 1 (rc_w1).
//   - NOR cells: an erase sets the unit to 0xFF; F4 programming ANDs the bits in (the F4 has no
//     check); the F1 refuses a cell that is not 0xFFFF with PGERR unless 0x0000 is written.
//   - write protection (WRPERR, WRPRTERR), the F4 PG/PSIZE checks (PGSERR, PGPERR), the F4 data
//     cache (8 lines of 16 bytes filled by CPU loads while DCEN is set, emptied by DCRST), the F1
//     HSI (off: BSY never clears).
//   - faults: what the real part punishes (a register write or a flash access while BSY: a
//     stalled bus; an erase of another sector or page: lost code; DCRST with the cache enabled;
//     a wrong key) is collected in `faults` for the tests to find empty.
// Fault injection: `fail_next_with` (the next operation ends with these SR flags and no effect),
// `weak_byte` (an erase leaves it 0x00), `corrupt_next_program`, `write_protected`.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "hal/stm32/flash_region.hpp"

namespace fake_flash {

using Log = std::vector<std::string>;

/// "CR<0001023A": a register write as the tests expect it.
inline std::string entry(const char* name, std::uint32_t value) {
    char text[40];
    std::snprintf(text, sizeof text, "%s<%08X", name, static_cast<unsigned>(value));
    return text;
}

/// The part common to both controllers: cells, keys, BSY, the log and the faults.
class Controller {
  public:
    explicit Controller(std::size_t size) : cells(size, 0x5A) {}
    Controller(const Controller&) = delete;
    Controller& operator=(const Controller&) = delete;
    virtual ~Controller() = default;

    /// A CPU load of a cell (what the driver's read16 does).
    virtual std::uint16_t read16(std::uintptr_t address) {
        load_check(address);
        return cell(offset_of(address));
    }

    [[nodiscard]] std::uintptr_t address() const {
        return reinterpret_cast<std::uintptr_t>(cells.data());
    }
    /// The half-word at `offset` in the array (little-endian), bypassing any cache.
    [[nodiscard]] std::uint16_t cell(std::size_t offset) const {
        return static_cast<std::uint16_t>(cells[offset] | (cells[offset + 1] << 8U));
    }
    /// An operation of someone else still running for `reads` status reads.
    void busy_with_earlier_operation(std::uint32_t reads) {
        pending_ = Op::Earlier;
        busy_left_ = reads;
    }
    [[nodiscard]] bool busy() const { return pending_ != Op::None; }
    [[nodiscard]] std::size_t stores() const { return stores_; }

    std::vector<std::uint8_t> cells; ///< the unit, initially an older record (0x5A)
    Log log;                         ///< register writes and half-word stores, in order
    std::vector<std::string> faults;
    std::uint32_t status_reads = 0;
    bool locked = true;
    bool locked_until_reset = false;
    bool write_protected = false;
    bool stuck_busy = false;
    std::uint32_t busy_reads = 2;
    std::uint32_t fail_next_with = 0;
    std::size_t weak_byte = static_cast<std::size_t>(-1);
    bool corrupt_next_program = false;

  protected:
    enum class Op : std::uint8_t { None, Earlier, Erase, Program };

    virtual void complete(Op op, std::size_t offset, std::uint16_t value) = 0;

    void write_key(std::uint32_t value) {
        log.push_back(entry("KEYR", value));
        if (!locked || locked_until_reset) {
            return;
        }
        if (key_stage_ == 0 && value == hal::stm32::flash::reg::KEY1) {
            key_stage_ = 1;
        } else if (key_stage_ == 1 && value == hal::stm32::flash::reg::KEY2) {
            key_stage_ = 0;
            locked = false;
        } else {
            key_stage_ = 0;
            locked_until_reset = true;
            faults.emplace_back("wrong key sequence: bus error, locked until reset");
        }
    }

    /// A register write: none may land while BSY is set.
    void write_check(const char* name, std::uint32_t value) {
        log.push_back(entry(name, value));
        if (busy()) {
            faults.push_back(std::string{name} + " written while BSY: the bus stalls");
        }
    }

    /// A FLASH_SR write: the flags written 1 are cleared (rc_w1).
    void clear_flags(std::uint32_t value, std::uint32_t& sr) {
        write_check("SR", value);
        sr &= ~value;
    }

    /// A FLASH_CR write (LOCK and STRT at the family's bits) into `cr`; true when it starts an
    /// erase. A locked FLASH_CR ignores every write but the one setting LOCK.
    bool write_command(std::uint32_t value, std::uint32_t lock, std::uint32_t strt,
                       std::uint32_t& cr) {
        write_check("CR", value);
        if (busy()) {
            return false;
        }
        if (locked) {
            if ((value & lock) == 0) {
                faults.emplace_back("FLASH_CR written while locked: ignored");
            }
            return false;
        }
        cr = value & ~(lock | strt);
        locked = (value & lock) != 0;
        return (value & strt) != 0 && !locked;
    }

    /// A half-word store: logged, inside the unit, not while BSY.
    bool store_check(std::uintptr_t address, std::uint16_t value) {
        ++stores_;
        char text[40];
        std::snprintf(text, sizeof text, "cell %04zX<%04X", offset_of(address),
                      static_cast<unsigned>(value));
        log.emplace_back(text);
        if (busy()) {
            faults.emplace_back("flash store while BSY: the bus stalls");
        }
        if (address < this->address() || address + 2 > this->address() + cells.size()) {
            faults.emplace_back("store outside the unit");
            return false;
        }
        return true;
    }

    void load_check(std::uintptr_t address) {
        if (busy()) {
            faults.emplace_back("flash load while BSY: the CPU stalls until it ends");
        }
        if (address < this->address() || address + 2 > this->address() + cells.size()) {
            faults.emplace_back("load outside the unit");
        }
    }

    [[nodiscard]] std::size_t offset_of(std::uintptr_t address) const {
        return static_cast<std::size_t>(address - this->address());
    }

    void start(Op op, std::size_t offset = 0, std::uint16_t value = 0) {
        pending_ = op;
        pending_offset_ = offset;
        pending_value_ = value;
        busy_left_ = busy_reads;
    }

    /// One status read: true while BSY; the operation completes on the read that sees it end.
    bool poll() {
        ++status_reads;
        if (pending_ == Op::None) {
            return false;
        }
        if (stuck_busy || busy_left_ > 0) {
            busy_left_ = busy_left_ > 0 ? busy_left_ - 1 : 0;
            return true;
        }
        const Op op = pending_;
        pending_ = Op::None;
        if (op != Op::Earlier) {
            complete(op, pending_offset_, pending_value_);
        }
        return false;
    }

    /// The effect of a completed erase or programming; false when `fail_next_with` took its place.
    bool apply(Op op, std::size_t offset, std::uint16_t value, std::uint32_t& sr, bool and_bits) {
        if (fail_next_with != 0) {
            sr |= fail_next_with;
            fail_next_with = 0;
            return false;
        }
        if (op == Op::Erase) {
            for (std::size_t i = 0; i < cells.size(); ++i) {
                cells[i] = i == weak_byte ? 0x00 : 0xFF;
            }
            return true;
        }
        std::uint16_t stored = and_bits ? static_cast<std::uint16_t>(cell(offset) & value) : value;
        if (corrupt_next_program) {
            stored = static_cast<std::uint16_t>(stored ^ 0x0100U);
            corrupt_next_program = false;
        }
        cells[offset] = static_cast<std::uint8_t>(stored & 0xFFU);
        cells[offset + 1] = static_cast<std::uint8_t>(stored >> 8U);
        return true;
    }

  private:
    Op pending_ = Op::None;
    std::size_t pending_offset_ = 0;
    std::uint16_t pending_value_ = 0;
    std::uint32_t busy_left_ = 0;
    int key_stage_ = 0;
    std::size_t stores_ = 0;
};

/// The STM32F411 flash interface with sector 7 as its array.
class FakeF411 final : public Controller {
  public:
    static constexpr std::uintptr_t kBase = 0x40023C00;
    static constexpr std::uint32_t SR_EOP = 1U << 0, SR_OPERR = 1U << 1, SR_WRPERR = 1U << 4,
                                   SR_PGAERR = 1U << 5, SR_PGPERR = 1U << 6, SR_PGSERR = 1U << 7,
                                   SR_RDERR = 1U << 8, SR_BSY = 1U << 16;
    static constexpr std::uint32_t CR_PG = 1U << 0, CR_SER = 1U << 1, CR_STRT = 1U << 16,
                                   CR_LOCK = 1U << 31;
    static constexpr std::uint32_t ACR_DCEN = 1U << 10, ACR_DCRST = 1U << 12;

    FakeF411() : Controller(128U * 1024U) {}

    std::uint32_t read(std::uintptr_t address) {
        switch (address - kBase) {
        case 0x00: return acr;
        case 0x0C: return poll() ? (sr | SR_BSY) : sr;
        case 0x10: return cr | (locked ? CR_LOCK : 0U);
        default: faults.emplace_back("read of an unmodelled register"); return 0;
        }
    }

    void write(std::uintptr_t address, std::uint32_t value) {
        switch (address - kBase) {
        case 0x00: write_acr(value); return;
        case 0x04: write_key(value); return;
        case 0x0C: clear_flags(value, sr); return;
        case 0x10: write_cr(value); return;
        default: faults.emplace_back("write of an unmodelled register"); return;
        }
    }

    /// A CPU load: through the data cache while DCEN is set.
    std::uint16_t read16(std::uintptr_t address) override {
        load_check(address);
        const std::size_t offset = offset_of(address);
        if ((acr & ACR_DCEN) == 0) {
            return cell(offset);
        }
        const std::size_t line = offset & ~std::size_t{15};
        for (const auto& [start, bytes] : lines_) {
            if (start == line) {
                return static_cast<std::uint16_t>(bytes[offset - line] |
                                                  (bytes[offset - line + 1] << 8U));
            }
        }
        std::array<std::uint8_t, 16> bytes{};
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            bytes[i] = cells[line + i];
        }
        if (lines_.size() == 8) {
            lines_.erase(lines_.begin());
        }
        lines_.emplace_back(line, bytes);
        return cell(offset);
    }

    void write16(std::uintptr_t address, std::uint16_t value) {
        if (!store_check(address, value)) {
            return;
        }
        if (locked || (cr & CR_PG) == 0) {
            sr |= SR_PGSERR; // a store to the flash without the programming sequence
        } else if (((cr >> 8U) & 3U) != 1U) {
            sr |= SR_PGPERR; // a half-word store at another parallelism
        } else if (write_protected) {
            sr |= SR_WRPERR;
        } else {
            start(Op::Program, offset_of(address), value);
        }
    }

    std::uint32_t acr = 0x703; ///< LATENCY 3, PRFTEN, ICEN, DCEN: the board's setting
    std::uint32_t cr = 0;      ///< without LOCK (see `locked`)
    std::uint32_t sr = 0;      ///< the flags, without BSY
    std::uint32_t erase_psize = 0xFF;

  private:
    void write_acr(std::uint32_t value) {
        log.push_back(entry("ACR", value));
        if ((value & ACR_DCRST) != 0) {
            if (((value | acr) & ACR_DCEN) != 0) {
                faults.emplace_back("DCRST written with the data cache enabled: ignored");
            } else {
                lines_.clear();
            }
        }
        acr = value;
    }

    void write_cr(std::uint32_t value) {
        if (!write_command(value, CR_LOCK, CR_STRT, cr)) {
            return;
        }
        const std::uint32_t snb = (value >> 3U) & 0xFU;
        if ((value & CR_SER) == 0 || snb != 7) {
            faults.push_back("STRT for sector " + std::to_string(snb) + ", not sector 7");
            return;
        }
        erase_psize = (value >> 8U) & 3U;
        if (write_protected) {
            sr |= SR_WRPERR;
            return;
        }
        start(Op::Erase);
    }

    void complete(Op op, std::size_t offset, std::uint16_t value) override {
        (void)apply(op, offset, value, sr, true);
    }

    std::vector<std::pair<std::size_t, std::array<std::uint8_t, 16>>> lines_;
};

/// The STM32F103 FPEC with page 63 as its array.
class FakeF103 final : public Controller {
  public:
    static constexpr std::uintptr_t kBase = 0x40022000, kRccCr = 0x40021000;
    static constexpr std::uint32_t kPage = 0x0800FC00;
    static constexpr std::uint32_t SR_BSY = 1U << 0, SR_PGERR = 1U << 2, SR_WRPRTERR = 1U << 4,
                                   SR_EOP = 1U << 5;
    static constexpr std::uint32_t CR_PG = 1U << 0, CR_PER = 1U << 1, CR_MER = 1U << 2,
                                   CR_STRT = 1U << 6, CR_LOCK = 1U << 7;

    FakeF103() : Controller(1024U) {}

    std::uint32_t read(std::uintptr_t address) {
        if (address == kRccCr) {
            return hsi_on ? 0x3U : 0U; // HSION, HSIRDY
        }
        switch (address - kBase) {
        case 0x0C: return poll() ? (sr | SR_BSY) : sr;
        case 0x10: return cr | (locked ? CR_LOCK : 0U);
        case 0x14: return ar;
        default: faults.emplace_back("read of an unmodelled register"); return 0;
        }
    }

    void write(std::uintptr_t address, std::uint32_t value) {
        switch (address - kBase) {
        case 0x04: write_key(value); return;
        case 0x0C: clear_flags(value, sr); return;
        case 0x10: write_cr(value); return;
        case 0x14:
            write_check("AR", value);
            ar = value;
            return;
        default: faults.emplace_back("write of an unmodelled register"); return;
        }
    }

    void write16(std::uintptr_t address, std::uint16_t value) {
        if (!store_check(address, value)) {
            return;
        }
        if (locked || (cr & CR_PG) == 0 || (cr & CR_PER) != 0) {
            faults.emplace_back("half-word store outside a programming sequence: ignored");
        } else if (write_protected) {
            sr |= SR_WRPRTERR;
        } else if (cell(offset_of(address)) != 0xFFFF && value != 0) {
            sr |= SR_PGERR; // PM0075 §2.3.2: a cell not erased is skipped
        } else {
            start(Op::Program, offset_of(address), value);
            stuck_busy = stuck_busy || !hsi_on;
        }
    }

    bool hsi_on = true;
    std::uint32_t cr = 0; ///< without LOCK (see `locked`)
    std::uint32_t sr = 0; ///< the flags, without BSY
    std::uint32_t ar = 0;

  private:
    void write_cr(std::uint32_t value) {
        if (!write_command(value, CR_LOCK, CR_STRT, cr)) {
            return;
        }
        if ((value & CR_PER) == 0 || (value & CR_MER) != 0 || ar != kPage) {
            faults.emplace_back("STRT for another page or a mass erase");
            return;
        }
        if (write_protected) {
            sr |= SR_WRPRTERR;
            return;
        }
        start(Op::Erase);
        stuck_busy = stuck_busy || !hsi_on;
    }

    void complete(Op op, std::size_t offset, std::uint16_t value) override {
        if (apply(op, offset, value, sr, false)) {
            sr |= SR_EOP;
        }
    }
};

/// The Access policy of stm32::flash::Region over one fake.
template <class Fake> struct AccessTo {
    static inline Fake* fake = nullptr;
    static std::uint32_t read(std::uintptr_t address) { return fake->read(address); }
    static void write(std::uintptr_t address, std::uint32_t value) { fake->write(address, value); }
    static std::uint16_t read16(std::uintptr_t address) { return fake->read16(address); }
    static void write16(std::uintptr_t address, std::uint16_t value) {
        fake->write16(address, value);
    }
};

} // namespace fake_flash

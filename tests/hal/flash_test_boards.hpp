#pragma once
// The two boards' flash regions over their fake controllers, and the fixture every flash test
// starts from: a fake with an older record in its cells, the region over the fake's array with
// small poll bounds (a stuck BSY ends a test at once).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "fake_flash_controller.hpp"
#include "hal/flash.hpp"
#include "hal/stm32f1/flash.hpp"
#include "hal/stm32f4/flash.hpp"

namespace flash_test {

struct F411 {
    using Fake = fake_flash::FakeF411;
    using Region = hal::stm32f4::BasicFlashSector7<fake_flash::AccessTo<Fake>>;
    /// RM0383 §3.8.4 flags and what they mean to hal/flash.hpp.
    static constexpr std::array<std::pair<std::uint32_t, hal::FlashError>, 5> kFlags{{
        {Fake::SR_WRPERR, hal::FlashError::WriteProtected},
        {Fake::SR_PGAERR, hal::FlashError::ProgramError},
        {Fake::SR_PGPERR, hal::FlashError::ProgramError},
        {Fake::SR_PGSERR, hal::FlashError::ProgramError},
        {Fake::SR_OPERR, hal::FlashError::ProgramError},
    }};
};

struct F103 {
    using Fake = fake_flash::FakeF103;
    using Region = hal::stm32f1::BasicFlashPage63<fake_flash::AccessTo<Fake>>;
    /// PM0075 §3.4 flags.
    static constexpr std::array<std::pair<std::uint32_t, hal::FlashError>, 2> kFlags{{
        {Fake::SR_WRPRTERR, hal::FlashError::WriteProtected},
        {Fake::SR_PGERR, hal::FlashError::ProgramError},
    }};
};

inline constexpr hal::stm32::flash::PollLimits kPolls{500, 50};

template <class Board> class OnFake : public ::testing::Test {
  protected:
    using Fake = typename Board::Fake;
    using Region = typename Board::Region;

    OnFake() { fake_flash::AccessTo<Fake>::fake = &fake; }

    /// The unit erased without the driver (a test that starts from blank cells).
    void blank() { std::fill(fake.cells.begin(), fake.cells.end(), std::uint8_t{0xFF}); }

    /// Register writes to `name` ("KEYR", "CR", ...) in the log.
    [[nodiscard]] std::size_t writes_to(const std::string& name) const {
        return static_cast<std::size_t>(
            std::count_if(fake.log.begin(), fake.log.end(),
                          [&](const std::string& e) { return e.rfind(name + "<", 0) == 0; }));
    }

    Fake fake;
    Region region{fake.address(), kPolls};
};

} // namespace flash_test

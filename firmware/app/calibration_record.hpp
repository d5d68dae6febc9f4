#pragma once
// The calibration record a board keeps in its reserved flash region (hal/flash.hpp), and the
// order it is written in. Little-endian, 112 bytes:
//    0  u32  magic "MCAL"            written last: the commit mark
//    4  u16  version (1)             6  u16  record length (112)
//    8  u8   WHO_AM_I it was measured on
//    9  u8   GYRO_CONFIG.FS_SEL      10  u8  ACCEL_CONFIG.AFS_SEL      11  u8  0
//   12  i32 x 24  the values (mpu6050::CalibrationQ24: accel offset, accel gain row-major,
//                 gyro offset, gyro gain row-major; Q7.24, g and rad/s, board axes)
//  108  u16  CRC-16/CCITT-FALSE of bytes 4..107          110  u16  0
// Saving erases the region, programs bytes 4..111, then the magic. A power loss after the erase
// leaves an erased region ("no record"); one before the magic is complete leaves a body without
// its mark ("incomplete": ignored). Loading never writes.
#include <cstddef>
#include <cstdint>

#include "drivers/mpu6050/convert.hpp"
#include "drivers/mpu6050/sensor_calibration.hpp"
#include "firmware/protocol/crc16.hpp"
#include "hal/flash.hpp"

namespace app {

inline constexpr std::uint32_t kRecordMagic = 0x4C41434DU; // "MCAL" in memory order
inline constexpr std::uint16_t kRecordVersion = 1;
inline constexpr std::size_t kRecordBytes = 112;
inline constexpr std::size_t kRecordCrcOffset = 108;

/// What a board stores: the calibration and what it was measured with.
struct CalibrationRecord {
    std::uint8_t who_am_i = 0;
    mpu6050::GyroRange gyro_range = mpu6050::GyroRange::Dps250;
    mpu6050::AccelRange accel_range = mpu6050::AccelRange::G2;
    mpu6050::CalibrationQ24 values{};
};

/// Why a stored record is not used.
enum class RecordError : std::uint8_t {
    Empty,       ///< the region is erased: no record
    Incomplete,  ///< a body without its commit mark: a save was interrupted
    NotARecord,  ///< other bytes than a record
    Version,     ///< a record of another version or length
    Crc,         ///< the CRC does not match: corrupt
    OtherSensor, ///< measured on a part with another WHO_AM_I
    OtherRanges, ///< measured at other full-scale ranges
};

constexpr const char* to_string(RecordError e) {
    switch (e) {
    case RecordError::Empty: return "no record";
    case RecordError::Incomplete: return "incomplete record (a save was interrupted)";
    case RecordError::NotARecord: return "not a calibration record";
    case RecordError::Version: return "record of another version";
    case RecordError::Crc: return "record CRC mismatch";
    case RecordError::OtherSensor: return "record of another sensor (WHO_AM_I differs)";
    case RecordError::OtherRanges: return "record measured at other full-scale ranges";
    }
    return "record error";
}

namespace detail {
constexpr void put_u16(std::uint8_t* b, std::uint32_t v) {
    b[0] = static_cast<std::uint8_t>(v & 0xFFU);
    b[1] = static_cast<std::uint8_t>((v >> 8U) & 0xFFU);
}
constexpr void put_u32(std::uint8_t* b, std::uint32_t v) {
    put_u16(b, v & 0xFFFFU);
    put_u16(b + 2, v >> 16U);
}
constexpr std::uint32_t get_u16(const std::uint8_t* b) {
    return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8U;
}
constexpr std::uint32_t get_u32(const std::uint8_t* b) {
    return get_u16(b) | get_u16(b + 2) << 16U;
}

/// The 24 values in record order, as pointers into a CalibrationQ24 (one walk for both ways).
template <class C, class F> constexpr void for_each_value(C& c, F&& f) {
    std::size_t k = 0;
    for (auto& v : c.accel_offset) {
        f(k++, v);
    }
    for (auto& row : c.accel_gain) {
        for (auto& v : row) {
            f(k++, v);
        }
    }
    for (auto& v : c.gyro_offset) {
        f(k++, v);
    }
    for (auto& row : c.gyro_gain) {
        for (auto& v : row) {
            f(k++, v);
        }
    }
}
} // namespace detail

/// The record's bytes (kRecordBytes), commit mark included.
constexpr void encode_record(const CalibrationRecord& r, std::uint8_t (&out)[kRecordBytes]) {
    for (std::uint8_t& b : out) {
        b = 0;
    }
    detail::put_u32(out, kRecordMagic);
    detail::put_u16(out + 4, kRecordVersion);
    detail::put_u16(out + 6, kRecordBytes);
    out[8] = r.who_am_i;
    out[9] = static_cast<std::uint8_t>(r.gyro_range);
    out[10] = static_cast<std::uint8_t>(r.accel_range);
    detail::for_each_value(r.values, [&out](std::size_t k, const std::int32_t& v) {
        detail::put_u32(out + 12 + 4 * k, static_cast<std::uint32_t>(v));
    });
    detail::put_u16(out + kRecordCrcOffset,
                    protocol::crc16_ccitt_false(out + 4, kRecordCrcOffset - 4));
}

/// The record in `bytes` (a region's first kRecordBytes), or why there is none.
constexpr hal::Result<CalibrationRecord, RecordError> decode_record(const std::uint8_t* bytes) {
    const std::uint32_t magic = detail::get_u32(bytes);
    if (magic != kRecordMagic) {
        bool body_erased = true;
        for (std::size_t i = 4; i < kRecordBytes; ++i) {
            body_erased = body_erased && bytes[i] == 0xFFU;
        }
        const bool magic_torn = (magic & 0xFFFFU) == (kRecordMagic & 0xFFFFU) &&
                                (magic >> 16U) == 0xFFFFU; // the first half-word only
        if (magic == 0xFFFFFFFFU) {
            return hal::Err{body_erased ? RecordError::Empty : RecordError::Incomplete};
        }
        return hal::Err{magic_torn ? RecordError::Incomplete : RecordError::NotARecord};
    }
    if (detail::get_u16(bytes + 4) != kRecordVersion ||
        detail::get_u16(bytes + 6) != kRecordBytes) {
        return hal::Err{RecordError::Version};
    }
    if (detail::get_u16(bytes + kRecordCrcOffset) !=
        protocol::crc16_ccitt_false(bytes + 4, kRecordCrcOffset - 4)) {
        return hal::Err{RecordError::Crc};
    }
    if (bytes[9] > 3U || bytes[10] > 3U) {
        return hal::Err{RecordError::NotARecord}; // a valid CRC over impossible fields
    }
    CalibrationRecord r;
    r.who_am_i = bytes[8];
    r.gyro_range = static_cast<mpu6050::GyroRange>(bytes[9]);
    r.accel_range = static_cast<mpu6050::AccelRange>(bytes[10]);
    detail::for_each_value(r.values, [bytes](std::size_t k, std::int32_t& v) {
        v = static_cast<std::int32_t>(detail::get_u32(bytes + 12 + 4 * k));
    });
    return r;
}

/// The record, checked against the sensor it would be applied to.
constexpr hal::Result<CalibrationRecord, RecordError>
matching_record(const hal::Result<CalibrationRecord, RecordError>& loaded, std::uint8_t who_am_i,
                mpu6050::GyroRange gyro, mpu6050::AccelRange accel) {
    if (!loaded.ok()) {
        return loaded;
    }
    const CalibrationRecord& r = loaded.value();
    if (r.who_am_i != who_am_i) {
        return hal::Err{RecordError::OtherSensor};
    }
    if (r.gyro_range != gyro || r.accel_range != accel) {
        return hal::Err{RecordError::OtherRanges};
    }
    return loaded;
}

/// Loads the record of a flash region (reads only).
template <class Flash> hal::Result<CalibrationRecord, RecordError> load_record(const Flash& flash) {
    static_assert(hal::is_flash_region_v<Flash>, "a flash region (hal/flash.hpp)");
    static_assert(kRecordBytes % hal::kFlashProgramUnit == 0, "whole program units");
    if (flash.size() < kRecordBytes) {
        return hal::Err{RecordError::Empty};
    }
    return decode_record(flash.data());
}

/// Erases the region and writes the record, its commit mark last.
template <class Flash> hal::FlashStatus save_record(Flash& flash, const CalibrationRecord& r) {
    static_assert(hal::is_flash_region_v<Flash>, "a flash region (hal/flash.hpp)");
    std::uint8_t bytes[kRecordBytes];
    encode_record(r, bytes);
    if (const hal::FlashStatus s = flash.erase(); !s.ok()) {
        return s;
    }
    if (const hal::FlashStatus s = flash.program(4, bytes + 4, kRecordBytes - 4); !s.ok()) {
        return s;
    }
    return flash.program(0, bytes, 4);
}

} // namespace app

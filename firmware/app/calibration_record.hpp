#pragma once
// The calibration record a board keeps in its reserved flash region (hal/flash.hpp), and the
// order it is written in. Little-endian, 124 bytes:
//    0  u32  magic "MCAL"            written last: the commit mark
//    4  u16  version (1)             6  u16  record length (124)
//    8  u8   WHO_AM_I it was measured on
//    9  u8   GYRO_CONFIG.FS_SEL      10  u8  ACCEL_CONFIG.AFS_SEL      11  u8  0
//   12  i32 x 24  the values (mpu6050::CalibrationQ24: accel offset, accel gain row-major,
//                 gyro offset, gyro gain row-major; Q7.24, g and rad/s, board axes)
//  108  i16 x 3   the gyro offset registers (XG/YG/ZG_OFFS_USR; 0 when not used)
//  114  i16 x 3   the change of the accelerometer offset registers from the factory trim
//  120  u16  CRC-16/CCITT-FALSE of bytes 4..119               122  u16  0
// Saving erases the region, programs bytes 4..123, then the magic. A power loss after the erase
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
inline constexpr std::size_t kRecordBytes = 124;
inline constexpr std::size_t kRecordChipOffset = 108;
inline constexpr std::size_t kRecordCrcOffset = 120;

/// What a board stores: the calibration and what it was measured with.
struct CalibrationRecord {
    std::uint8_t who_am_i = 0;
    mpu6050::GyroRange gyro_range = mpu6050::GyroRange::Dps250;
    mpu6050::AccelRange accel_range = mpu6050::AccelRange::G2;
    mpu6050::CalibrationQ24 values{};
    /// What is in the sensor's own offset registers (`cal chip`): the gyro's values and the
    /// accelerometer's change from its factory trim (+-16 g LSB, even).
    std::int16_t chip_gyro[3] = {0, 0, 0};
    std::int16_t chip_accel_delta[3] = {0, 0, 0};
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

} // namespace detail

/// The number of values in a calibration, and value k of it in the record's order: accel
/// offset (0..2), accel gain row-major (3..11), gyro offset (12..14), gyro gain (15..23).
inline constexpr std::size_t kCalibrationValues = 24;
constexpr std::int32_t& value_at(mpu6050::CalibrationQ24& c, std::size_t k) {
    const bool gyro = k >= 12U;
    const std::size_t i = gyro ? k - 12U : k;
    std::int32_t(&offset)[3] = gyro ? c.gyro_offset : c.accel_offset;
    std::int32_t(&gain)[3][3] = gyro ? c.gyro_gain : c.accel_gain;
    return i < 3U ? offset[i] : gain[((i - 3U) / 3U) % 3U][(i - 3U) % 3U];
}
constexpr std::int32_t value_at(const mpu6050::CalibrationQ24& c, std::size_t k) {
    const bool gyro = k >= 12U;
    const std::size_t i = gyro ? k - 12U : k;
    const std::int32_t(&offset)[3] = gyro ? c.gyro_offset : c.accel_offset;
    const std::int32_t(&gain)[3][3] = gyro ? c.gyro_gain : c.accel_gain;
    return i < 3U ? offset[i] : gain[((i - 3U) / 3U) % 3U][(i - 3U) % 3U];
}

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
    for (std::size_t k = 0; k < kCalibrationValues; ++k) {
        detail::put_u32(out + 12 + 4 * k, static_cast<std::uint32_t>(value_at(r.values, k)));
    }
    for (std::size_t i = 0; i < 3; ++i) {
        detail::put_u16(out + kRecordChipOffset + 2 * i,
                        static_cast<std::uint16_t>(r.chip_gyro[i]));
        detail::put_u16(out + kRecordChipOffset + 6 + 2 * i,
                        static_cast<std::uint16_t>(r.chip_accel_delta[i]));
    }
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
    if (bytes[9] > 3U || bytes[10] > 3U || bytes[11] != 0U ||
        detail::get_u16(bytes + kRecordCrcOffset + 2) != 0U) {
        return hal::Err{RecordError::NotARecord}; // impossible or reserved fields set
    }
    CalibrationRecord r;
    r.who_am_i = bytes[8];
    r.gyro_range = static_cast<mpu6050::GyroRange>(bytes[9]);
    r.accel_range = static_cast<mpu6050::AccelRange>(bytes[10]);
    for (std::size_t k = 0; k < kCalibrationValues; ++k) {
        value_at(r.values, k) = static_cast<std::int32_t>(detail::get_u32(bytes + 12 + 4 * k));
    }
    for (std::size_t i = 0; i < 3; ++i) {
        r.chip_gyro[i] =
            static_cast<std::int16_t>(detail::get_u16(bytes + kRecordChipOffset + 2 * i));
        r.chip_accel_delta[i] =
            static_cast<std::int16_t>(detail::get_u16(bytes + kRecordChipOffset + 6 + 2 * i));
    }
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

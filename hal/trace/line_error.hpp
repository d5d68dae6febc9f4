#pragma once
// Why a register-trace line is not valid (docs/trace-format.md, "Errors"): the problems the line
// reader (line.hpp) finds and the one message each gives, `NAME:LINE: expected WHAT, found
// WHAT-WAS-THERE`, the same from the host parser and the emulated boards' replay. Freestanding.
#include <cstddef>
#include <cstdint>

#include "hal/trace/text.hpp"

namespace hal::trace {

/// What was wrong with a line; write_error() has the text of each.
enum class Problem : std::uint8_t {
    None,
    LineTooLong,          ///< count: the line's length, limit: the longest accepted
    NulByte,              ///< a NUL byte in the text
    Header,               ///< token: the first line
    HeaderMissing,        ///< end of file before the header
    Version,              ///< token: the version field
    MetadataKey,          ///< token: the line
    MetadataAfterRecords, ///< token: the line
    FieldCount,           ///< count: fields found
    Time,                 ///< token: the time field
    Operation,            ///< token: the operation field
    RecoverAddress,       ///< token: the address field
    Address,              ///< token: the address field
    OddHex,               ///< which, token: the byte field
    TooManyBytes,         ///< which, count: bytes found, limit: bytes allowed
    BadHexDigit,          ///< which, token: the byte field, count: the 1-based column
    UnknownStatus,        ///< token: the status field
    WriteWithRead,        ///< tx, rx
    BareReadWithTx,       ///< tx
    ReadWithoutTx,        ///< tx
    OkReadWithoutRx,      ///< rx
    FailedReadWithRx,     ///< rx
    RecoverWithBytes,     ///< a recover with data
    TimeBackwards,        ///< token: the time field
};

struct LineError {
    Problem problem = Problem::None;
    long line = 0;
    Chars token;                 ///< the offending text (views into the line)
    const char* which = nullptr; ///< "bytes written" or "bytes read" for a byte field
    std::uint64_t count = 0;     ///< what was found (fields, bytes, characters, a column)
    std::uint64_t limit = 0;     ///< what is allowed
    Chars tx;                    ///< the byte fields, for the consistency problems
    Chars rx;
};

/// What a line with `p` should have had, as a message says it. A byte-field problem's text
/// follows the field's name ("bytes written"); LineTooLong's and TooManyBytes' precede the limit.
constexpr const char* expected_text(Problem p) {
    switch (p) {
    case Problem::None: return "nothing";
    case Problem::LineTooLong: return "a line of at most ";
    case Problem::NulByte: return "text";
    case Problem::Header:
    case Problem::HeaderMissing: return "the header line 'imu-trace 1'";
    case Problem::Version: return "trace version 1";
    case Problem::MetadataKey: return "metadata as '@key: value' (key in a-z 0-9 _)";
    case Problem::MetadataAfterRecords: return "metadata before the first transaction";
    case Problem::FieldCount: return "6 fields 'TIME ADDR OP TX RX STATUS'";
    case Problem::Time: return "a time in seconds with at most 6 decimals (e.g. 0.012500)";
    case Problem::Operation: return "an operation w, wr, r or recover";
    case Problem::RecoverAddress: return "'-' as the address of a recover line";
    case Problem::Address: return "a 7-bit address 0x00..0x7F";
    case Problem::OddHex: return "as pairs of hex digits or '-'";
    case Problem::TooManyBytes: return "of at most ";
    case Problem::BadHexDigit: return "as hex digits";
    case Problem::UnknownStatus:
        // A list, without "or": the QEMU image cuts a message at 120 characters.
        return "a status ok, addr_nack, data_nack, timeout, bus_busy, arb_lost, unsupported, "
               "malformed";
    case Problem::WriteWithRead: return "a write with '-' read";
    case Problem::BareReadWithTx: return "'-' written for a bare read";
    case Problem::ReadWithoutTx: return "bytes written before the repeated START";
    case Problem::OkReadWithoutRx: return "bytes read for a successful read";
    case Problem::FailedReadWithRx: return "'-' read for a failed read";
    case Problem::RecoverWithBytes: return "'-' '-' as the bytes of a recover line";
    case Problem::TimeBackwards: return "a time not before the previous transaction's";
    }
    return "?";
}

/// `NAME:LINE: expected WHAT, found WHAT-WAS-THERE` (docs/trace-format.md, "Errors").
template <class Sink> void write_error(Sink& out, Chars name, const LineError& e) {
    const Problem p = e.problem;
    const bool byte_field =
        p == Problem::OddHex || p == Problem::TooManyBytes || p == Problem::BadHexDigit;
    put(out, name);
    put_char(out, ':');
    put_decimal(out, static_cast<std::uint64_t>(e.line));
    put(out, ": expected ");
    if (byte_field) {
        put(out, e.which);
        put_char(out, ' ');
    }
    put(out, expected_text(p));
    if (p == Problem::LineTooLong || p == Problem::TooManyBytes) {
        put_decimal(out, e.limit);
        put(out, p == Problem::LineTooLong ? " characters" : " bytes");
    }
    put(out, ", found ");
    // A byte field of a consistency message: upper case, as the writer gives it.
    const auto put_field = [&out](const char* label, Chars hex) {
        put(out, label);
        for (std::size_t i = 0; i < hex.size; ++i) {
            put_char(out, hex[i] == '-' ? '-' : kHexDigits[hex_value(hex[i])]);
        }
    };
    switch (p) {
    case Problem::None: put(out, "nothing"); break;
    case Problem::NulByte: put(out, "a NUL byte"); break;
    case Problem::HeaderMissing: put(out, "end of file"); break;
    case Problem::RecoverWithBytes: put(out, "data"); break;
    case Problem::LineTooLong: put_decimal(out, e.count); break;
    case Problem::FieldCount:
        put_decimal(out, e.count);
        put(out, e.count == 1 ? " field" : " fields");
        break;
    case Problem::TooManyBytes:
        put_decimal(out, e.count);
        put(out, " bytes");
        break;
    case Problem::WriteWithRead:
        put_field("tx ", e.tx);
        put_field(" rx ", e.rx);
        break;
    case Problem::BareReadWithTx:
    case Problem::ReadWithoutTx: put_field("tx ", e.tx); break;
    case Problem::OkReadWithoutRx:
    case Problem::FailedReadWithRx: put_field("rx ", e.rx); break;
    case Problem::Header:
    case Problem::Version:
    case Problem::MetadataKey:
    case Problem::MetadataAfterRecords:
    case Problem::Time:
    case Problem::Operation:
    case Problem::RecoverAddress:
    case Problem::Address:
    case Problem::OddHex:
    case Problem::BadHexDigit:
    case Problem::UnknownStatus:
    case Problem::TimeBackwards:
        put_quoted(out, e.token);
        if (p == Problem::OddHex) {
            put(out, " (odd number of digits)");
        } else if (p == Problem::BadHexDigit) {
            put(out, " (bad digit at column ");
            put_decimal(out, e.count);
            put_char(out, ')');
        }
        break;
    }
}

} // namespace hal::trace

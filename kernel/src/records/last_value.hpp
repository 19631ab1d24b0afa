#pragma once
// A record cut inside its last value and given a line break again (an editor adds one on saving)
// still holds its declared count of values ("2906" -> "29", "-.1790158E-03" -> "-.179015"): only
// the last value's shape or its column shows the cut. Shared by the line-based readers. Not
// installed.
#include <cstddef>
#include <string>
#include <string_view>

namespace runsafe::records_detail {

/// How a format separates the values of a data line.
enum class ValueSeparators {
  blanks,         ///< blanks and tabs (K-NET/KiK-net, eqsig txt, COSMOS V2)
  blanks_commas,  ///< blanks, tabs and commas (JMA csv)
  peer,           ///< blanks, and a sign after a digit or '.' (PEER's run-together Fortran numbers)
};

/// Fixed-width fields a format's header declares (COSMOS V2's Fortran format).
struct DeclaredFields {
  std::size_t width = 0;  ///< the field width, 0: none declared
  std::string format;     ///< the format as written, e.g. "(1E15.6)", for the message
  std::size_t line = 0;   ///< the line that declares it
};

/// Refuses (InputError naming the file, the last value's line, the value and what the others
/// show) a last value of bytes[begin, end) that looks cut: the data lines' values other than the
/// last one all agree on a property a cut loses, and the last value lacks it —
///   - all in E-notation: the last has no exponent, or fewer exponent digits than each of them;
///   - all without an exponent and with one count of digits after the point: the last has fewer;
///   - all in fixed-width right-aligned columns (each value in its place on a line ends at one
///     column, the declared field's end if the header declares one): the last ends before its
///     column.
/// A rule needs at least 16 other values. Free-format data (values of differing shapes and
/// places) are never refused. The others are walked only when the value before the last, or the
/// one in its place on the line before, shows more than the last: a file whose last value looks
/// like its neighbours costs its last two lines.
/// `fmt_name` begins the message ("PEER AT2", "K-NET").
void check_last_value(std::string_view bytes, std::size_t begin, std::size_t end, ValueSeparators separators,
                      std::string_view fmt_name, const std::string& name, const DeclaredFields& declared = {});

}  // namespace runsafe::records_detail

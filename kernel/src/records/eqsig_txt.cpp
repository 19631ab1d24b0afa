// eqsig text reader: line 1 a record name, line 2 "<npts> <dt>", then the values (one a line in
// eqsig's own files; any whitespace layout is accepted). The format states no unit, so the caller
// must give it: the reader refuses rather than guess.
#include "last_value.hpp"
#include "runsafe/hash.hpp"
#include "text_scan.hpp"

namespace runsafe::records_detail {

bool looks_like_eqsig_txt(std::string_view bytes) {
  LineCursor c(bytes);
  std::string_view l1, l2, l3;
  if (!c.next(l1) || !c.next(l2) || !c.next(l3)) return false;
  const auto t1 = tokens(l1), t2 = tokens(l2), t3 = tokens(l3);
  if (t1.empty() || t2.size() != 2 || t3.size() != 1) return false;
  bool name_is_text = false;
  for (auto t : t1) name_is_text = name_is_text || !to_double(t);
  const auto n = to_int(t2[0]);
  const auto dt = to_double(t2[1]);
  return name_is_text && n && *n >= 2 && dt && *dt > 0.0 && to_double(t3[0]).has_value();
}

namespace {
// The reading itself; parse_eqsig_txt adds the last-value check (two functions, as in knet.cpp).
Motion read_eqsig_txt(std::string_view bytes, const std::string& name, const RecordOptions& o,
                      std::size_t& data_begin) {
  LineCursor c(bytes);
  std::string_view title, line;
  if (!c.next(title)) throw InputError(name, 1, "eqsig txt: empty file; expected a record name line");
  if (!c.next(line))
    throw InputError(name, 2, "eqsig txt: file ends after line 1; expected \"<npts> <dt>\" on line 2");
  const auto t = tokens(line);
  if (t.size() != 2)
    throw InputError(name, 2,
                     fmt::format("eqsig txt: expected \"<npts> <dt>\" on line 2, got \"{}\"",
                                 printable(trim(line))));
  const auto npts = to_int(t[0]);
  if (!npts || *npts < 2)
    throw InputError(name, 2,
                     fmt::format("eqsig txt: npts: expected an integer >= 2, got \"{}\"", printable(t[0])));
  const auto dt = to_double(t[1]);
  if (!dt || !(*dt > 0.0))
    throw InputError(name, 2,
                     fmt::format("eqsig txt: dt: expected a time step > 0 [s], got \"{}\"", printable(t[1])));
  if (!o.unit)
    throw InputError(name, 0,
                     "eqsig txt: the file states no unit; give the unit of the values "
                     "(m/s2, gal or g)");
  data_begin = c.offset();
  std::vector<double> a;
  a.reserve(safe_reserve(*npts, bytes.size(), 2));
  std::size_t last = 2;
  while (c.next(line)) {
    const auto v = tokens(line);
    if (v.empty()) continue;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (a.size() == static_cast<std::size_t>(*npts))
        throw InputError(name, c.line(),
                         fmt::format("eqsig txt: more values than npts = {} (line 2)", *npts));
      a.push_back(number_or_throw(v[k], name, c.line(), fmt::format("value {}", a.size() + 1)));
    }
    last = c.line();
  }
  if (a.size() < static_cast<std::size_t>(*npts))
    throw InputError(name, last,
                     fmt::format("eqsig txt: file ends after {} values; npts = {} (line 2) expected",
                                 a.size(), *npts));
  Provenance p;
  p.source = name;
  p.format = "eqsig-txt";
  p.sha256 = sha256_hex(bytes);
  p.event = printable(trim(title), 80);
  p.notes = fmt::format("eqsig txt, values in {} (as given by the caller; the file states none)",
                        unit_name(*o.unit));
  return Motion(std::move(a), *dt, *o.unit, 0.0, std::move(p));
}

}  // namespace

Motion parse_eqsig_txt(std::string_view bytes, const std::string& name, const RecordOptions& o) {
  std::size_t data_begin = 0;
  Motion m = read_eqsig_txt(bytes, name, o, data_begin);
  // eqsig writes no final line break, so only the last value's shape shows a cut inside it
  // (last_value.hpp): "-3.15E-05" cut to "-3.1" still makes npts values.
  check_last_value(bytes, data_begin, bytes.size(), ValueSeparators::blanks, "eqsig txt", name);
  return m;
}

}  // namespace runsafe::records_detail

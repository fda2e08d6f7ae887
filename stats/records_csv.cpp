// SPDX-License-Identifier: BSD-3-Clause
#include "stats/records_csv.hpp"

#include "plume/numbers.hpp"

#include <charconv>
#include <cstddef>
#include <string>
#include <stdexcept>

namespace olfsearch::stats {

namespace {

constexpr const char* kHeader = "policy,index,seed,steps,status,hits,error";

std::string quoted(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

// One CSV record, which may span lines inside quotes. False at the end of input.
bool read_fields(std::istream& in, std::vector<std::string>& fields) {
  fields.assign(1, std::string());
  bool quoted_field = false;
  bool any = false;
  char c = 0;
  while (in.get(c)) {
    any = true;
    if (quoted_field) {
      if (c == '"') {
        if (in.peek() == '"') {
          fields.back() += '"';
          in.get();
        } else {
          quoted_field = false;
        }
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted_field = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      return true;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return any;
}

template <class T>
T number(const std::string& text, const char* what, long line) {
  const std::optional<unsigned long long> whole = plume::read_unsigned(text);
  const auto value = whole ? static_cast<T>(*whole) : T{};
  if (!whole || static_cast<unsigned long long>(value) != *whole) {
    throw std::invalid_argument("records CSV line " + std::to_string(line) + ": " + what +
                                " is not a whole number: '" + text + "'");
  }
  return value;
}

}  // namespace

void write_records_csv_header(std::ostream& out) { out << kHeader << '\n'; }

void write_records_csv(std::ostream& out, const std::string& policy, std::span<const eval::EpisodeRecord> records) {
  // Lines are formatted into a buffer that leaves in large pieces: a run is often 10^6
  // lines, and the stream's formatting field by field costs about as much as a fast
  // policy's episodes on the other ranks of a job while rank 0 writes.
  constexpr std::size_t kPiece = std::size_t{1} << 16;
  const std::string label = quoted(policy);
  std::string buffer;
  buffer.reserve(kPiece + 256);
  const auto append = [&buffer](auto value) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    buffer.append(digits, end);
  };
  for (const eval::EpisodeRecord& r : records) {
    buffer += label;
    buffer += ',';
    append(r.index);
    buffer += ',';
    append(r.seed);
    buffer += ',';
    append(r.steps);
    buffer += ',';
    buffer += to_string(r.status);
    buffer += ',';
    append(r.hits);
    buffer += ',';
    if (!r.error.empty()) buffer += quoted(r.error);
    buffer += '\n';
    if (buffer.size() >= kPiece) {
      out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

std::vector<LabelledRecord> read_records_csv(std::istream& in) {
  std::vector<std::string> fields;
  if (!read_fields(in, fields)) throw std::invalid_argument("records CSV is empty");
  std::string header;
  for (std::size_t i = 0; i < fields.size(); ++i) header += (i == 0 ? "" : ",") + fields[i];
  if (header != kHeader) {
    throw std::invalid_argument("records CSV: expected the header '" + std::string(kHeader) + "', got '" +
                                header + "'");
  }
  std::vector<LabelledRecord> out;
  for (long line = 2; read_fields(in, fields); ++line) {
    if (fields.size() == 1 && fields[0].empty()) continue;  // a blank line
    if (fields.size() != 7) {
      throw std::invalid_argument("records CSV line " + std::to_string(line) + ": expected 7 fields, got " +
                                  std::to_string(fields.size()));
    }
    LabelledRecord r;
    r.policy = fields[0];
    r.record.index = number<std::uint64_t>(fields[1], "index", line);
    r.record.seed = number<std::uint64_t>(fields[2], "seed", line);
    r.record.steps = number<long>(fields[3], "steps", line);
    r.record.status = eval::parse_status(fields[4]);
    r.record.hits = number<long>(fields[5], "hits", line);
    r.record.error = fields[6];
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace olfsearch::stats

#include "edenet_localization/io/positions_table.hpp"

#include <cctype>
#include <map>

#include "edenet_localization/io/byte_buffer.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/text_table.hpp"

namespace edenet::io {

namespace {
enum class Column { kEast, kNorth, kX, kY, kZ, kDistance, kTrace };

Column columnNamed(std::string name, const std::string& file) {
  std::string key;
  for (char ch : name)
    if (ch != '"' && ch != '\'') key += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  static const std::map<std::string, Column> kNames = {
      {"e", Column::kEast},      {"east", Column::kEast},       {"easting", Column::kEast},
      {"n", Column::kNorth},     {"north", Column::kNorth},     {"northing", Column::kNorth},
      {"x", Column::kX},         {"y", Column::kY},             {"z", Column::kZ},
      {"elevation", Column::kZ}, {"altitude", Column::kZ},      {"distance", Column::kDistance},
      {"trace", Column::kTrace}};
  const auto it = kNames.find(key);
  if (it == kNames.end())
    throw ImportError(file, "header column '" + name + "'",
                      "unknown (E, N, x, y, Z, elevation, altitude, distance, trace)");
  return it->second;
}
}  // namespace

PositionsTable readPositionsTable(const std::string& file) {
  const NumericTable t = parseNumericTable(loadText(file), file, 0);
  std::vector<Column> columns;
  const size_t width = t.rows.empty() ? 0 : t.rows[0].size();
  if (t.had_header) {
    for (const std::string& name : t.header) columns.push_back(columnNamed(name, file));
  } else if (width == 3) {  // GPS.xyz, RGPR's coord/topo files
    columns.push_back(Column::kEast), columns.push_back(Column::kNorth), columns.push_back(Column::kZ);
  } else if (width == 2) {  // GPRPy's profile .txt
    columns.push_back(Column::kDistance), columns.push_back(Column::kZ);
  } else {
    throw ImportError(file, "header", "no header line naming the columns (only 3 columns read as E,N,Z, 2 as distance,elevation)");
  }
  if (t.rows.empty()) throw ImportError(file, "rows", "no position rows");
  if (t.rows[0].size() != columns.size())
    throw ImportError(file, "line " + std::to_string(t.line_numbers[0]),
                      std::to_string(t.rows[0].size()) + " columns, the header names " + std::to_string(columns.size()));
  std::map<Column, size_t> at;
  for (size_t c = 0; c < columns.size(); ++c)
    if (!at.emplace(columns[c], c).second) throw ImportError(file, "header column " + std::to_string(c + 1), "repeats a column");
  const bool en = at.count(Column::kEast) || at.count(Column::kNorth);
  const bool xy = at.count(Column::kX) || at.count(Column::kY);
  if (en && xy) throw ImportError(file, "header", "mixes E/N with x/y");
  if (en != (at.count(Column::kEast) && at.count(Column::kNorth)))
    throw ImportError(file, "header", "needs both E and N");
  if (xy != (at.count(Column::kX) && at.count(Column::kY))) throw ImportError(file, "header", "needs both x and y");
  if (at.count(Column::kTrace) && at.count(Column::kDistance))
    throw ImportError(file, "header", "has both a trace and a distance column (one key)");

  PositionsTable out;
  out.horizontal = en || xy;
  out.east_north = en;
  out.elevation = at.count(Column::kZ) > 0;
  if (!out.horizontal && !out.elevation) throw ImportError(file, "header", "names no position column");
  const bool keyed = at.count(Column::kTrace) || at.count(Column::kDistance);
  out.key = at.count(Column::kTrace) ? PositionsTable::Key::kTrace
            : keyed                  ? PositionsTable::Key::kDistance
                                     : PositionsTable::Key::kRow;
  const auto index = [&at](Column c) { return at.count(c) ? at.at(c) : 0; };
  const size_t h0 = index(en ? Column::kEast : Column::kX), h1 = index(en ? Column::kNorth : Column::kY);
  const size_t z = index(Column::kZ);
  const size_t key_column = index(out.key == PositionsTable::Key::kTrace ? Column::kTrace : Column::kDistance);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double>& row = t.rows[r];
    out.xyz.push_back({out.horizontal ? row[h0] : 0.0, out.horizontal ? row[h1] : 0.0,
                       out.elevation ? row[z] : 0.0});
    out.line_numbers.push_back(t.line_numbers[r]);
    if (!keyed) continue;
    const double key = row[key_column];
    if (!out.keys.empty() && !(key > out.keys.back()))
      throw ImportError(file, "line " + std::to_string(t.line_numbers[r]),
                        std::string(out.key == PositionsTable::Key::kTrace ? "trace numbers" : "distances") +
                            " do not increase");
    out.keys.push_back(key);
  }
  return out;
}

}  // namespace edenet::io

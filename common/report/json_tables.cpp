#include "common/report/json_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/report/html_escape.h"

namespace duo {
namespace {

using nlohmann::json;

bool is_scalar(const json& v) {
  if (v.is_primitive()) return true;
  return v.is_array() && std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_primitive(); });
}

std::string cell(const json& v) {
  if (v.is_null()) return "<span class=\"na\" title=\"no value (e.g. the PSNR of identical images)\">&mdash;</span>";
  if (v.is_number()) return format_number(v);
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) {
    // Prose (a formula, a mask spec) wraps instead of widening the table.
    const std::string& text = v.get_ref<const std::string&>();
    return text.size() > 40 ? "<span class=\"prose\">" + html_escape(text) + "</span>" : html_escape(text);
  }
  if (is_scalar(v)) {
    std::string s;
    for (const json& e : v) s += (s.empty() ? "" : ", ") + cell(e);
    return s;
  }
  return "<code>" + html_escape(v.dump()) + "</code>";
}

// A key as a table header or row name, with its definition as a tooltip.
std::string key_html(const std::string& key, const std::map<std::string, std::string>& hints, const char* tag,
                     std::string cls = "") {
  auto it = hints.find(key);
  std::string open = std::string("<") + tag, title;
  if (it != hints.end()) {
    cls += cls.empty() ? "hint" : " hint";
    title = " title=\"" + html_escape(it->second) + "\"";
  }
  if (!cls.empty()) open += " class=\"" + cls + "\"";
  return open + title + ">" + html_escape(key) + "</" + tag + ">";
}

// Keys of the scalar members of `rows`' values, in first-seen order.
std::vector<std::string> scalar_columns(const std::vector<const json*>& rows) {
  std::vector<std::string> columns;
  for (const json* row : rows)
    for (const auto& [k, v] : row->items())
      if (is_scalar(v) && std::find(columns.begin(), columns.end(), k) == columns.end()) columns.push_back(k);
  // A range's bounds (x_min, x_max; x_min_px, x_max_px) say what a row is, so
  // they lead, min first.
  auto has = [&](const std::string& c) { return std::find(columns.begin(), columns.end(), c) != columns.end(); };
  std::vector<std::string> ordered;
  for (const std::string& c : columns)
    if (const std::size_t at = c.find("_min"); at != std::string::npos && at > 0) {
      const std::string upper = c.substr(0, at) + "_max" + c.substr(at + 4);
      if (!has(upper)) continue;
      ordered.push_back(c);
      ordered.push_back(upper);
    }
  for (const std::string& c : columns)
    if (std::find(ordered.begin(), ordered.end(), c) == ordered.end()) ordered.push_back(c);
  return ordered;
}

class Writer {
 public:
  explicit Writer(const std::map<std::string, std::string>& hints) : hints_(hints) {}
  std::string html;

  // Each heading opens a block (a heading and its tables) that the page lays
  // out side by side with the others.
  void heading(const std::string& path) {
    close();
    html += "<div class=\"block\"><h3>" + html_escape(path) + "</h3>\n";
    open_ = true;
  }
  void close() {
    if (open_) html += "</div>\n";
    open_ = false;
  }

  void key_value_table(const json& object) {
    html += "<table class=\"kv\">\n";
    for (const auto& [k, v] : object.items())
      if (is_scalar(v)) html += "<tr>" + key_html(k, hints_, "th") + "<td>" + cell(v) + "</td></tr>\n";
    html += "</table>\n";
  }

  // One row per named object, one column per scalar key any of them has.
  void matrix_table(const std::vector<std::string>& names, const std::vector<const json*>& rows) {
    const std::vector<std::string> columns = scalar_columns(rows);
    if (columns.empty()) return;
    html += "<table class=\"matrix\">\n<tr><th></th>";
    for (const std::string& c : columns) html += key_html(c, hints_, "th");
    html += "</tr>\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      html += "<tr><th class=\"row\">" + html_escape(names[r]) + "</th>";
      for (const std::string& c : columns)
        html += "<td>" + (rows[r]->contains(c) ? cell((*rows[r])[c]) : std::string()) + "</td>";
      html += "</tr>\n";
    }
    html += "</table>\n";
  }

  void array_table(const json& array) {
    std::vector<const json*> rows;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < array.size(); ++i)
      if (array[i].is_object()) {
        rows.push_back(&array[i]);
        names.push_back(std::to_string(i));
      }
    matrix_table(names, rows);
  }

  void section(const std::string& path, const json& value) {
    if (value.is_array()) {
      heading(path);
      array_table(value);
      return;
    }
    const bool has_scalars = std::any_of(value.begin(), value.end(), is_scalar);
    std::vector<std::string> names;
    std::vector<const json*> rows;
    for (const auto& [k, v] : value.items())
      if (v.is_object()) {
        names.push_back(k);
        rows.push_back(&v);
      }
    if (has_scalars || !scalar_columns(rows).empty()) heading(path);
    if (has_scalars) key_value_table(value);
    matrix_table(names, rows);
    // What the tables above could not hold: arrays of objects, and objects
    // nested in a row.
    for (const auto& [k, v] : value.items())
      if (v.is_array() && !is_scalar(v)) section(path + " \u203a " + k, v);
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (const auto& [k, v] : rows[r]->items())
        if (!is_scalar(v)) section(path + " \u203a " + names[r] + " \u203a " + k, v);
  }

  // Nested objects as dotted keys, for the two-column renders table.
  static void flatten(const json& object, const std::string& prefix, json& out) {
    for (const auto& [k, v] : object.items()) {
      if (v.is_object()) flatten(v, prefix + k + ".", out);
      else out[prefix + k] = v;
    }
  }

  void renders_table(const json& reference, const json& test) {
    json flat[2] = {json::object(), json::object()};
    flatten(reference, "", flat[0]);
    flatten(test, "", flat[1]);
    std::vector<std::string> keys;
    for (const json& f : flat)
      for (const auto& [k, v] : f.items())
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    heading("renders");
    html += "<table class=\"matrix\">\n<tr><th></th><th>reference</th><th>test</th></tr>\n";
    for (const std::string& k : keys) {
      html += "<tr>" + key_html(k, hints_, "th", "row");
      for (const json& f : flat) html += "<td>" + (f.contains(k) ? cell(f[k]) : std::string()) + "</td>";
      html += "</tr>\n";
    }
    html += "</table>\n";
  }

 private:
  const std::map<std::string, std::string>& hints_;
  bool open_ = false;
};

}  // namespace

std::string format_number(const json& number) {
  char buf[64];
  if (number.is_number_integer() || number.is_number_unsigned()) {
    // Digits in groups of three, separated by a narrow no-break space.
    std::string digits = number.dump(), out;
    const std::size_t sign = digits[0] == '-' ? 1 : 0;
    for (std::size_t i = 0; i < digits.size(); ++i) {
      if (i > sign && (digits.size() - i) % 3 == 0) out += "\u202f";
      out += digits[i];
    }
    return out;
  }
  const double v = number.get<double>();
  if (v == 0.0) return "0";
  const double a = std::abs(v);
  if (a < 1e-3 || a >= 1e5) {
    std::snprintf(buf, sizeof buf, "%.3e", v);
    return buf;
  }
  const int decimals = std::max(0, 3 - int(std::floor(std::log10(a))));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  // 0.2500 reads better as 0.25; the significance is the same.
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string json_tables_html(const json& comparison, const std::map<std::string, std::string>& hints) {
  Writer w(hints);
  if (!comparison.is_object()) {
    if (!comparison.is_null()) w.html += "<pre>" + html_escape(comparison.dump(2)) + "</pre>\n";
    return w.html;
  }
  if (std::any_of(comparison.begin(), comparison.end(), is_scalar)) {
    w.heading("summary");
    w.key_value_table(comparison);
  }
  const bool renders = comparison.contains("reference") && comparison["reference"].is_object() &&
                       comparison.contains("test") && comparison["test"].is_object();
  for (const auto& [k, v] : comparison.items()) {
    if (renders && (k == "reference" || k == "test")) continue;
    if (k == "definitions" && v.is_object()) continue;  // the page shows them as definitions
    if (!is_scalar(v)) w.section(k, v);
  }
  if (renders) w.renders_table(comparison["reference"], comparison["test"]);
  w.close();
  return w.html.empty() ? w.html : "<div class=\"tables\">\n" + w.html + "</div>\n";
}

}  // namespace duo

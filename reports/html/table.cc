#include "reports/html/table.h"

#include "reports/html/page.h"

namespace irl::reports::html {
namespace {

std::string ClassAttribute(const std::string& cls) { return cls.empty() ? "" : " class=\"" + cls + "\""; }

}  // namespace

std::string ValueCell(const Json& v, std::optional<bool> good_when) {
  if (v.is_null()) return "<td class=\"na\">n/a</td>";
  if (v.is_boolean() && good_when) {
    const bool b = v.get<bool>();
    return std::string("<td class=\"") + (b == *good_when ? "good" : "bad") + "\">" + (b ? "yes" : "no") + "</td>";
  }
  if (v.is_boolean()) return std::string("<td>") + (v.get<bool>() ? "yes" : "no") + "</td>";
  return "<td" + ClassAttribute(v.is_number() ? "num" : "") + ">" + Escape(Text(v)) + "</td>";
}

Row& Row::Td(const std::string& text, const std::string& td_class) { return TdHtml(Escape(text), td_class); }

Row& Row::TdHtml(const std::string& html, const std::string& td_class) {
  cells_ += "<td" + ClassAttribute(td_class) + ">" + html + "</td>";
  return *this;
}

Row& Row::TdCode(const std::string& text) { return TdHtml("<code>" + Escape(text) + "</code>"); }

Row& Row::TdNum(long long n) { return TdHtml(std::to_string(n), "num"); }

Row& Row::TdValue(const Json& v, std::optional<bool> good_when) { return Cell(ValueCell(v, good_when)); }

Row& Row::TdSpan(int columns, const std::string& html, const std::string& td_class) {
  cells_ += "<td colspan=\"" + std::to_string(columns) + "\"" + ClassAttribute(td_class) + ">" + html + "</td>";
  return *this;
}

Row& Row::Th(const std::string& html) {
  cells_ += "<th>" + html + "</th>";
  return *this;
}

Row& Row::Cell(const std::string& td) {
  cells_ += td;
  return *this;
}

std::string Row::Html() const { return "<tr" + ClassAttribute(tr_class_) + ">" + cells_ + "</tr>"; }

Table::Table(std::string id, std::vector<std::string> headers, std::string table_class)
    : id_(std::move(id)), table_class_(std::move(table_class)), headers_(std::move(headers)) {}

Table& Table::Add(const Row& row) {
  rows_.push_back(row.Html());
  return *this;
}

Table& Table::Add(const std::vector<Row>& rows) {
  for (const Row& r : rows) Add(r);
  return *this;
}

Table& Table::OneLine() {
  one_line_ = true;
  return *this;
}

Table& Table::NoHead() {
  head_ = false;
  return *this;
}

Table& Table::WhenEmpty(std::string html) {
  when_empty_ = std::move(html);
  return *this;
}

std::string Table::Html() const {
  std::string s = "<table" + (id_.empty() ? "" : " id=\"" + Escape(id_) + "\"") + ClassAttribute(table_class_) + ">";
  if (head_) {
    s += "<thead><tr>";
    for (const std::string& h : headers_) s += "<th>" + h + "</th>";
    s += "</tr></thead>";
  }
  const std::string end_of_line = one_line_ ? "" : "\n";
  s += "<tbody>" + end_of_line;
  for (const std::string& r : rows_) s += r + end_of_line;
  if (rows_.empty() && !when_empty_.empty()) {
    s += Row().TdSpan(static_cast<int>(headers_.size()), when_empty_, "muted").Html() + end_of_line;
  }
  return s + "</tbody></table>";
}

}  // namespace irl::reports::html

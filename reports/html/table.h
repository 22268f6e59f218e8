// The table and row builders every page uses instead of hand-written <tr>/<td> strings.
//
//   Table t("grasps", {"#", "object", "held"});
//   t.Add(Row(failed ? "fail" : "").TdNum(i).TdValue(object).TdValue(held, true));
//   t.WhenEmpty("No grasp attempt in this episode.");
//   s += t.Html() + "\n";
//
// Td* escape what they are given; TdHtml, Th, headers and WhenEmpty take trusted markup.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/html/json_fields.h"

namespace irl::reports::html {

// The <td> of a value: null = "n/a" (class na); booleans as yes / no, classed good or bad when
// good_when says which is good; numbers right-aligned (class num); the rest as Text(v).
std::string ValueCell(const Json& v, std::optional<bool> good_when = std::nullopt);

class Row {
 public:
  // tr_class: the row's class ("fail", "head", ...); empty = none.
  explicit Row(std::string tr_class = "") : tr_class_(std::move(tr_class)) {}

  Row& Td(const std::string& text, const std::string& td_class = "");     // escaped text
  Row& TdHtml(const std::string& html, const std::string& td_class = "");  // trusted markup
  Row& TdCode(const std::string& text);                                    // <td><code>text</code></td>
  Row& TdNum(long long n);                                                 // an integer, class num
  Row& TdValue(const Json& v, std::optional<bool> good_when = std::nullopt);  // ValueCell
  Row& TdSpan(int columns, const std::string& html = "", const std::string& td_class = "");  // colspan
  Row& Th(const std::string& html);   // a header cell inside the row
  Row& Cell(const std::string& td);   // a whole <td>...</td> made elsewhere

  // "<tr ...>cells</tr>", no newline.
  std::string Html() const;

 private:
  std::string tr_class_;
  std::string cells_;
};

class Table {
 public:
  // id, table_class: the <table>'s attributes (empty = none). headers: the markup of each
  // <th> of the single header row.
  Table(std::string id, std::vector<std::string> headers, std::string table_class = "");

  Table& Add(const Row& row);
  Table& Add(const std::vector<Row>& rows);

  // Without a newline after <tbody> and after each row (for one-row tables).
  Table& OneLine();

  // Without <thead> (for tables whose rows carry their own Th cells).
  Table& NoHead();

  // When no row was added, Html() shows one row spanning every column with this markup.
  Table& WhenEmpty(std::string html);

  std::size_t rows() const { return rows_.size(); }

  // "<table ...><thead>...</thead><tbody>\nrows</tbody></table>", no trailing newline.
  std::string Html() const;

 private:
  std::string id_, table_class_;
  std::vector<std::string> headers_;
  std::vector<std::string> rows_;  // each row's markup
  bool one_line_ = false;
  bool head_ = true;
  std::string when_empty_;
};

}  // namespace irl::reports::html

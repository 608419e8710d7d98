#pragma once
// The report's content as plain data: sections of paragraphs, tables, figures and images.
// Built once from the Recording (build_document / build_comparison_document) and written twice,
// by html_writer and pdf_writer, so both always say the same thing.
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "report/plot_figure.h"

namespace report {

enum class Style { Normal, Pass, Fail, Note, Strong };

struct Cell {
  std::string text;
  Style style = Style::Normal;
};

struct Paragraph {
  std::string text;
  Style style = Style::Normal;
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<double> widths;   // relative column widths (PDF), one per column
  std::vector<bool> numeric;    // right-aligned columns
  std::vector<std::vector<Cell>> rows;
  std::vector<bool> row_fail;   // rows drawn on a red tint (a failed criterion)
};

// An existing PNG (a rendered frame) shown at the text width.
struct Image {
  std::string caption;
  std::filesystem::path png;
  std::string asset;  // file name under report_assets/
};

// A contact sheet: frames of one view in a grid, each with its time.
struct FrameSheet {
  struct Item {
    std::filesystem::path png;
    std::string label;  // "t = 40 ms"
    std::string asset;
  };
  std::string view;
  std::string caption;
  std::vector<Item> items;
};

using Block = std::variant<Paragraph, Table, Figure, Image, FrameSheet>;

struct Section {
  std::string id;     // HTML anchor
  std::string title;
  std::vector<Block> blocks;
  bool new_page = false;  // PDF: start on a fresh page
};

struct Document {
  std::string title;
  std::string subtitle;
  std::string program;     // "seatsim 0.1.0"
  std::string deck_hash;   // footer
  std::string verdict;     // "PASS" / "FAIL" / "INCOMPLETE" / "REPORTED" / "DIVERGED" / "INTERRUPTED" / "COMPARISON"
  bool pass = true;
  std::vector<Section> sections;
};

// A verdict drawn in the neutral accent colour: a comparison judges nothing, an incomplete run
// (nothing failed, something not assessed) is neither a pass nor a fail, nor is a run that had
// nothing to judge (reported only).
inline bool neutral_verdict(const Document& d) {
  return d.verdict == "COMPARISON" || d.verdict == "INCOMPLETE" || d.verdict == "REPORTED";
}

}  // namespace report

#pragma once
// Document -> report.pdf drawn with Cairo: A4 portrait, DejaVu Sans embedded, a header and a
// footer with "Page n of N" on every page, figures as vector graphics, tables that break
// between rows and repeat their header. Deterministic: no creation date is written.
#include <filesystem>
#include <string>

#include "report/document.h"

namespace report {

// A4 in PDF points (1/72 in).
inline constexpr double kPageWidth = 595.276;
inline constexpr double kPageHeight = 841.890;
inline constexpr double kMarginX = 50.0;       // left and right, pt (17.6 mm)
inline constexpr double kContentTop = 64.0;    // below the header, pt
inline constexpr double kContentBottom = 790.0;  // above the footer, pt

// The number of pages write_pdf would write: its whole layout, without drawing (for tests and
// for timing the layout).
int pdf_page_count(const Document& doc);

// Writes the PDF to `path` (the caller renames it into place). Throws std::runtime_error.
void write_pdf(const Document& doc, const std::filesystem::path& path);

}  // namespace report

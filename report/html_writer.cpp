#include "report/html_writer.h"

#include <fstream>
#include <mstch/mstch.hpp>
#include <sstream>
#include <stdexcept>

#include "report/plot_svg.h"

namespace report {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read report template " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string css_class(Style s) {
  switch (s) {
    case Style::Pass: return "pass";
    case Style::Fail: return "fail";
    case Style::Note: return "note";
    case Style::Strong: return "strong";
    default: return "";
  }
}

// Every block map carries all five kinds, so mustache never looks a missing kind up in the
// enclosing section.
mstch::map block_map() {
  return {{"paragraph", false}, {"table", false}, {"figure", false}, {"image", false}, {"frames", false}};
}

mstch::node table_node(const Table& t) {
  mstch::array header, rows;
  for (size_t c = 0; c < t.header.size(); ++c)
    header.push_back(mstch::map{{"text", t.header[c]}, {"css", std::string(c < t.numeric.size() && t.numeric[c] ? "num" : "")}});
  for (size_t r = 0; r < t.rows.size(); ++r) {
    mstch::array cells;
    for (size_t c = 0; c < t.rows[r].size(); ++c) {
      std::string css = css_class(t.rows[r][c].style);
      if (c < t.numeric.size() && t.numeric[c]) css += css.empty() ? "num" : " num";
      cells.push_back(mstch::map{{"text", t.rows[r][c].text}, {"css", css}});
    }
    const bool fail = r < t.row_fail.size() && t.row_fail[r];
    rows.push_back(mstch::map{{"cells", cells}, {"row_css", std::string(fail ? "fail-row" : "")}});
  }
  // Two-column item/value tables get a fixed key column so that stacked tables line up.
  const std::string kind = t.header.size() == 2 ? "kv" : "grid";
  return mstch::map{{"caption", t.caption}, {"header", header}, {"rows", rows}, {"kind", kind}};
}

}  // namespace

HtmlOutput render_html(const Document& doc, const std::filesystem::path& template_dir, const std::string& assets_dir,
                       const InteractiveInputs& interactive) {
  HtmlOutput out;
  out.assets.push_back({"report.css", read_text(template_dir / "report.css"), {}});
  mstch::array sections;
  int number = 0;
  for (const Section& s : doc.sections) {
    mstch::array blocks;
    for (const Block& b : s.blocks) {
      mstch::map m = block_map();
      if (const auto* p = std::get_if<Paragraph>(&b)) {
        m["paragraph"] = mstch::map{{"text", p->text}, {"css", css_class(p->style)}};
      } else if (const auto* t = std::get_if<Table>(&b)) {
        m["table"] = table_node(*t);
      } else if (const auto* f = std::get_if<Figure>(&b)) {
        const std::string name = f->id + ".svg";
        out.assets.push_back({name, render_svg(*f).svg, {}});
        m["figure"] = mstch::map{{"src", assets_dir + "/" + name}, {"caption", f->caption}, {"id", "fig-" + f->id}};
      } else if (const auto* im = std::get_if<Image>(&b)) {
        out.assets.push_back({im->asset, "", im->png});
        m["image"] = mstch::map{{"src", assets_dir + "/" + im->asset}, {"caption", im->caption}};
      } else if (const auto* fs = std::get_if<FrameSheet>(&b)) {
        mstch::array items;
        for (const FrameSheet::Item& it : fs->items) {
          out.assets.push_back({it.asset, "", it.png});
          items.push_back(mstch::map{{"src", assets_dir + "/" + it.asset}, {"label", it.label}});
        }
        m["frames"] = mstch::map{{"caption", fs->caption}, {"items", items}};
      }
      blocks.push_back(m);
    }
    sections.push_back(mstch::map{{"id", s.id}, {"title", s.title}, {"number", std::to_string(++number)}, {"blocks", blocks}});
  }
  InteractivePage page = interactive_page(doc, interactive, template_dir);
  mstch::array scripts(page.scripts.begin(), page.scripts.end());
  for (HtmlAsset& a : page.assets) out.assets.push_back(std::move(a));
  const mstch::map interactive_node{{"data_json", page.data_json}, {"scripts", scripts}};
  const mstch::map context{{"title", doc.title},
                           {"subtitle", doc.subtitle},
                           {"program", doc.program},
                           {"deck_hash", doc.deck_hash},
                           {"verdict", doc.verdict},
                           {"verdict_css", std::string(neutral_verdict(doc) ? "neutral" : doc.pass ? "pass" : "fail")},
                           {"assets", assets_dir},
                           {"sections", sections},
                           {"interactive", interactive_node}};
  // mstch's default escape also writes '/' as "&#x2F;"; escaping the five XML specials is
  // enough for text and quoted attributes and keeps paths readable. (mstch::config is global:
  // do not render reports on several threads at once.)
  mstch::config::escape = [](const std::string& s) { return xml_escape(s); };
  out.html = mstch::render(read_text(template_dir / "report.html"), context);
  return out;
}

}  // namespace report

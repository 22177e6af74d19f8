#include "view/page.hpp"

#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/diag.hpp"
#include "io/npz/npz.hpp"
#include "io/scenario_sources.hpp"

namespace psim {

namespace fs = std::filesystem;

namespace {

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto v = (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16) |
                   (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                   static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Text for inside <script>: "</" would end the element.
std::string script_safe(std::string s) {
  for (std::size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Array `name` of `dtype` (elements of `width` bytes), checked, not copied.
const NpyArray& array_of(const fs::path& file, const std::map<std::string, NpyArray>& npz, const std::string& name,
                         const char* dtype, std::size_t width) {
  const auto it = npz.find(name);
  if (it == npz.end() || it->second.dtype != dtype || it->second.bytes.size() / width < it->second.size)
    throw InputError(Diagnostic{file.string(), 0, 0,
                                fmt::format("has no array '{}' of dtype {}; is it the fcd.npz of `platoonsim run "
                                            "--fcd` (docs/outputs.md)?",
                                            name, dtype),
                                ""});
  return it->second;
}

template <class T>
std::vector<T> numbers(const fs::path& file, const std::map<std::string, NpyArray>& npz, const std::string& name,
                       const char* dtype) {
  const NpyArray& a = array_of(file, npz, name, dtype, sizeof(T));
  std::vector<T> v(a.size);
  std::memcpy(v.data(), a.bytes.data(), v.size() * sizeof(T));
  return v;
}

const std::vector<std::string>& strings(const fs::path& file, const std::map<std::string, NpyArray>& npz,
                                        const std::string& name) {
  const auto it = npz.find(name);
  if (it == npz.end() || it->second.dtype.rfind("<U", 0) != 0)
    throw InputError(Diagnostic{file.string(), 0, 0, fmt::format("has no string array '{}'", name), ""});
  return it->second.strings;
}

// The bytes of rows `rows` of column `name` (of element size `width`).
std::string pick(const std::map<std::string, NpyArray>& npz, const std::string& name, std::size_t width,
                 const std::vector<std::size_t>& rows) {
  const std::string& all = npz.at(name).bytes;
  std::string out(rows.size() * width, '\0');
  for (std::size_t k = 0; k < rows.size(); ++k) std::memcpy(&out[k * width], &all[rows[k] * width], width);
  return out;
}

// The viewer's script or style by file name (src/view/assets).
std::string asset(const std::string& name) {
  for (const EmbeddedFile& f : embedded_view_assets())
    if (f.name == name) return f.content;
  throw std::logic_error("viewer asset not embedded: " + name);
}

}  // namespace

std::string view_page(const fs::path& dir, const ViewOptions& opt) {
  const fs::path npz_file = dir / "fcd.npz", net_file = dir / "network.json";
  for (const fs::path& f : {npz_file, net_file})
    if (!fs::exists(f))
      throw InputError(Diagnostic{f.string(), 0, 0,
                                  "not found: the viewer replays the FCD output of a run; run it with `platoonsim run "
                                  "SCENARIO --fcd --out DIR` first (docs/viewer.md)",
                                  ""});
  std::ifstream net_in(net_file, std::ios::binary);
  const nlohmann::json net = nlohmann::json::parse(net_in, nullptr, false);
  if (!net.is_object() || !net.contains("lanes") || !net["lanes"].is_array() || !net.contains("stop_lines") ||
      !net.contains("signals"))
    throw InputError(Diagnostic{net_file.string(), 0, 0,
                                "is not the network.json of `platoonsim run --fcd` (an object with lanes, signals "
                                "and stop_lines)",
                                ""});
  const auto npz = read_npz(npz_file);

  // The records shown: those in [begin, end], every `every` s.
  const auto t = numbers<double>(npz_file, npz, "t", "<f8");
  // every column of a run's fcd.npz, of its dtype; those the page holds as long as `t`
  struct Column {
    const char* name;
    const char* dtype;
    std::size_t width;
    bool embedded;
  };
  for (const Column& c : {Column{"vehicle", "<i4", 4, true}, Column{"lane", "<i4", 4, false},
                          Column{"leader", "<i4", 4, false}, Column{"platoon", "<i4", 4, true},
                          Column{"x", "<f4", 4, true}, Column{"y", "<f4", 4, true}, Column{"angle", "<f4", 4, true},
                          Column{"pos", "<f4", 4, false}, Column{"speed", "<f4", 4, true},
                          Column{"accel", "<f4", 4, true}, Column{"gap", "<f4", 4, true},
                          Column{"class", "<i2", 2, true}, Column{"role", "|i1", 1, true}})
    if (array_of(npz_file, npz, c.name, c.dtype, c.width).size != t.size() && c.embedded)
      throw InputError(Diagnostic{npz_file.string(), 0, 0, fmt::format("array '{}' is not as long as 't'", c.name), ""});
  std::vector<std::size_t> rows;
  std::vector<double> frame_t;
  std::vector<std::size_t> frame_begin;  // rows of frame k: [frame_begin[k], frame_begin[k + 1])
  double record_t = std::numeric_limits<double>::quiet_NaN(), shown_until = -std::numeric_limits<double>::infinity();
  bool taking = false;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t[r] < opt.begin - 1e-9 || t[r] > opt.end + 1e-9) continue;
    if (!(t[r] == record_t)) {  // a record begins
      record_t = t[r];
      taking = !(opt.every > 0.0) || t[r] >= shown_until - 1e-9;
      if (taking) {
        frame_t.push_back(t[r]);
        frame_begin.push_back(rows.size());
        shown_until = t[r] + opt.every;
      }
    }
    if (taking) rows.push_back(r);
  }
  frame_begin.push_back(rows.size());

  // The page's data: the network, the tables, the records.
  nlohmann::json lanes = nlohmann::json::array();
  for (const auto& l : net["lanes"])
    lanes.push_back({{"id", l.value("id", "")}, {"internal", l.value("internal", false)},
                     {"shape", l.contains("shape") ? l["shape"] : nlohmann::json::array()}});
  const auto changes_t = numbers<double>(npz_file, npz, "signal_t", "<f8");
  const auto changes_id = numbers<std::int32_t>(npz_file, npz, "signal_id", "<i4");
  const auto class_length = npz.count("class_length") ? numbers<float>(npz_file, npz, "class_length", "<f4")
                                                      : std::vector<float>{};
  nlohmann::json data = {
      {"lanes", lanes},
      {"stop_lines", net["stop_lines"]},
      {"signals", net["signals"]},
      {"class_names", strings(npz_file, npz, "class_names")},
      {"class_length", class_length},
      {"role_names", strings(npz_file, npz, "role_names")},
      {"vehicle_ids", strings(npz_file, npz, "vehicle_ids")},
      {"frames", {{"t", frame_t}, {"begin", frame_begin}}},
      {"signal_changes", {{"t", changes_t}, {"id", changes_id}, {"state", strings(npz_file, npz, "signal_state")}}},
      {"columns",
       {{"vehicle", base64(pick(npz, "vehicle", 4, rows))},
        {"x", base64(pick(npz, "x", 4, rows))},
        {"y", base64(pick(npz, "y", 4, rows))},
        {"angle", base64(pick(npz, "angle", 4, rows))},
        {"speed", base64(pick(npz, "speed", 4, rows))},
        {"accel", base64(pick(npz, "accel", 4, rows))},
        {"gap", base64(pick(npz, "gap", 4, rows))},
        {"cls", base64(pick(npz, "class", 2, rows))},
        {"role", base64(pick(npz, "role", 1, rows))},
        {"platoon", base64(pick(npz, "platoon", 4, rows))}}}};
  for (const auto& s : data["stop_lines"])
    if (!s.is_object() || !s.contains("lane") || !s["lane"].is_number_integer() || s["lane"].get<long>() < 0 ||
        s["lane"].get<std::size_t>() >= lanes.size() || !s.contains("signal") || !s["signal"].is_number_integer() ||
        s["signal"].get<long>() < 0 || s["signal"].get<std::size_t>() >= net["signals"].size())
      throw InputError(Diagnostic{net_file.string(), 0, 0, "a stop line names a lane or signal that is not there", ""});

  // The title: the scenario's name from summary.json, when there is one.
  std::string title = dir.filename().string();
  if (std::ifstream in(dir / "summary.json"); in) {
    const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
    if (s.is_object() && s.contains("scenario") && s["scenario"].is_string()) title = s["scenario"].get<std::string>();
  }
  std::string legend;
  for (std::size_t k = 0; k < data["class_names"].size(); ++k)
    legend += fmt::format("<span class=\"swatch\" data-class=\"{}\"></span>{}", k,
                          html_escape(data["class_names"][k].get<std::string>()));

  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
          "style-src 'unsafe-inline'; img-src data:\">\n";
  page += "<title>platoonsim view: " + html_escape(title) + "</title>\n<style>\n" + asset("viewer.css") + "</style>\n</head>\n<body>\n";
  page += "<canvas id=\"map\"></canvas>\n<div id=\"bar\"><span id=\"title\">" + html_escape(title) +
          "</span><button id=\"play\">play</button><select id=\"speed\"><option>0.5</option><option selected>1"
          "</option><option>2</option><option>5</option><option>10</option><option>30</option><option>100</option>"
          "</select>x<input id=\"time\" type=\"range\" min=\"0\" max=\"0\" value=\"0\"><span id=\"clock\"></span></div>\n";
  page += "<div id=\"legend\">" + legend + " &nbsp; black core: platoon member, white core: platoon leader</div>\n";
  page += "<div id=\"info\"><div id=\"info-text\"></div><canvas id=\"chart\" width=\"360\" height=\"120\"></canvas></div>\n";
  page += "<script id=\"psim-data\" type=\"application/json\">" + script_safe(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) + "</script>\n";
  page += "<script>\n" + script_safe(asset("viewer_core.js")) + "</script>\n<script>\n" + script_safe(asset("viewer_ui.js")) +
          "for (const s of document.querySelectorAll('.swatch')) s.style.background = "
          "PsimView.classColor(Number(s.dataset.class));\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace psim

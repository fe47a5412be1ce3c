// Colour names, hex parsing and tabulated colour maps.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "motionlab/render.hpp"

namespace motionlab {
namespace render {
namespace {

// Tables sampled from matplotlib's published colour maps (viridis and
// plasma are CC0; coolwarm is Moreland's diverging map); interpolated linearly.
// viridis: 33 samples at t = k/32
constexpr float kViridis[33][3] = {
    {0.2670, 0.0049, 0.3294}, {0.2770, 0.0503, 0.3757}, {0.2823, 0.0950, 0.4173},
    {0.2829, 0.1359, 0.4534}, {0.2788, 0.1755, 0.4834}, {0.2706, 0.2141, 0.5071},
    {0.2590, 0.2515, 0.5247}, {0.2450, 0.2877, 0.5373}, {0.2297, 0.3224, 0.5457},
    {0.2143, 0.3556, 0.5512}, {0.1994, 0.3876, 0.5546}, {0.1856, 0.4186, 0.5568},
    {0.1727, 0.4488, 0.5579}, {0.1607, 0.4785, 0.5581}, {0.1490, 0.5081, 0.5573},
    {0.1378, 0.5375, 0.5549}, {0.1276, 0.5669, 0.5506}, {0.1206, 0.5964, 0.5436},
    {0.1206, 0.6258, 0.5335}, {0.1323, 0.6550, 0.5197}, {0.1579, 0.6838, 0.5017},
    {0.1966, 0.7118, 0.4792}, {0.2461, 0.7389, 0.4520}, {0.3041, 0.7647, 0.4199},
    {0.3692, 0.7889, 0.3829}, {0.4401, 0.8111, 0.3410}, {0.5160, 0.8312, 0.2943},
    {0.5958, 0.8487, 0.2433}, {0.6785, 0.8637, 0.1895}, {0.7624, 0.8764, 0.1371},
    {0.8456, 0.8873, 0.0997}, {0.9261, 0.8973, 0.1041}, {0.9932, 0.9062, 0.1439},
};
// plasma: 33 samples at t = k/32
constexpr float kPlasma[33][3] = {
    {0.0504, 0.0298, 0.5280}, {0.1324, 0.0223, 0.5633}, {0.1934, 0.0184, 0.5903},
    {0.2480, 0.0144, 0.6129}, {0.2999, 0.0096, 0.6316}, {0.3502, 0.0044, 0.6463},
    {0.3994, 0.0009, 0.6561}, {0.4477, 0.0021, 0.6602}, {0.4949, 0.0120, 0.6579},
    {0.5406, 0.0350, 0.6486}, {0.5844, 0.0686, 0.6328}, {0.6260, 0.1033, 0.6113},
    {0.6651, 0.1386, 0.5856}, {0.7018, 0.1740, 0.5573}, {0.7360, 0.2094, 0.5279},
    {0.7681, 0.2448, 0.4985}, {0.7982, 0.2802, 0.4695}, {0.8266, 0.3157, 0.4413},
    {0.8533, 0.3516, 0.4137}, {0.8784, 0.3879, 0.3866}, {0.9018, 0.4251, 0.3597},
    {0.9233, 0.4633, 0.3328}, {0.9426, 0.5026, 0.3058}, {0.9594, 0.5434, 0.2787},
    {0.9734, 0.5858, 0.2515}, {0.9842, 0.6297, 0.2246}, {0.9914, 0.6754, 0.1985},
    {0.9945, 0.7227, 0.1744}, {0.9930, 0.7717, 0.1548}, {0.9865, 0.8224, 0.1436},
    {0.9744, 0.8746, 0.1441}, {0.9568, 0.9282, 0.1524}, {0.9400, 0.9752, 0.1313},
};
// coolwarm: 33 samples at t = k/32
constexpr float kCoolwarm[33][3] = {
    {0.2298, 0.2987, 0.7537}, {0.2664, 0.3533, 0.8016}, {0.3042, 0.4069, 0.8453},
    {0.3433, 0.4594, 0.8841}, {0.3837, 0.5102, 0.9178}, {0.4252, 0.5591, 0.9461},
    {0.4677, 0.6056, 0.9685}, {0.5108, 0.6494, 0.9851}, {0.5543, 0.6901, 0.9955},
    {0.5978, 0.7273, 0.9998}, {0.6408, 0.7608, 0.9978}, {0.6831, 0.7900, 0.9898},
    {0.7240, 0.8149, 0.9757}, {0.7634, 0.8351, 0.9557}, {0.8006, 0.8504, 0.9300},
    {0.8353, 0.8605, 0.8990}, {0.8674, 0.8644, 0.8626}, {0.8995, 0.8475, 0.8178},
    {0.9256, 0.8255, 0.7711}, {0.9455, 0.7986, 0.7231}, {0.9595, 0.7670, 0.6741},
    {0.9675, 0.7308, 0.6247}, {0.9697, 0.6905, 0.5751}, {0.9660, 0.6461, 0.5259},
    {0.9567, 0.5980, 0.4773}, {0.9417, 0.5464, 0.4297}, {0.9214, 0.4914, 0.3834},
    {0.8959, 0.4331, 0.3387}, {0.8654, 0.3711, 0.2958}, {0.8302, 0.3047, 0.2549},
    {0.7906, 0.2314, 0.2162}, {0.7468, 0.1400, 0.1800}, {0.7057, 0.0156, 0.1502},
};

struct Named {
  const char* name;
  std::uint32_t rgb;
};

// matplotlib's single letters, the tab10 cycle and common CSS names.
const Named kNamed[] = {
    {"k", 0x000000}, {"w", 0xffffff}, {"r", 0xff0000}, {"g", 0x008000}, {"b", 0x0000ff},
    {"c", 0x00bfbf}, {"m", 0xbf00bf}, {"y", 0xbfbf00},
    {"C0", 0x1f77b4},
    {"C1", 0xff7f0e},
    {"C2", 0x2ca02c},
    {"C3", 0xd62728},
    {"C4", 0x9467bd},
    {"C5", 0x8c564b},
    {"C6", 0xe377c2},
    {"C7", 0x7f7f7f},
    {"C8", 0xbcbd22},
    {"C9", 0x17becf},
    {"orange", 0xffa500},
    {"gray", 0x808080},
    {"grey", 0x808080},
    {"purple", 0x800080},
    {"brown", 0xa52a2a},
    {"pink", 0xffc0cb},
    {"olive", 0x808000},
    {"cyan", 0x00ffff},
    {"magenta", 0xff00ff},
    {"yellow", 0xffff00},
    {"lightgray", 0xd3d3d3},
    {"darkgray", 0xa9a9a9},
    {"navy", 0x000080},
    {"teal", 0x008080},
    {"lime", 0x00ff00},
    {"gold", 0xffd700},
    {"darkgreen", 0x006400},
    {"darkred", 0x8b0000},
    {"darkblue", 0x00008b},
    {"lightblue", 0xadd8e6},
    {"skyblue", 0x87ceeb},
    {"salmon", 0xfa8072},
    {"tomato", 0xff6347},
    {"crimson", 0xdc143c},
    {"indigo", 0x4b0082},
    {"violet", 0xee82ee},
    {"maroon", 0x800000},
    {"silver", 0xc0c0c0},
    {"steelblue", 0x4682b4},
    {"firebrick", 0xb22222},
    {"forestgreen", 0x228b22},
    {"royalblue", 0x4169e1},
    {"black", 0x000000},
    {"white", 0xffffff},
    {"red", 0xff0000},
    {"green", 0x008000},
    {"blue", 0x0000ff},
    {"darkorange", 0xff8c00},
    {"lightgreen", 0x90ee90},
    {"tan", 0xd2b48c},
    {"khaki", 0xf0e68c},
    {"turquoise", 0x40e0d0},
    {"orchid", 0xda70d6},
    {"chocolate", 0xd2691e},
    {"slategray", 0x708090},
    {"beige", 0xf5f5dc},
    {"lightgrey", 0xd3d3d3},
    {"darkgrey", 0xa9a9a9},
    {"dimgray", 0x696969},
    {"tab:blue", 0x1f77b4},
    {"tab:orange", 0xff7f0e},
    {"tab:green", 0x2ca02c},
    {"tab:red", 0xd62728},
    {"tab:purple", 0x9467bd},
    {"tab:brown", 0x8c564b},
    {"tab:pink", 0xe377c2},
    {"tab:gray", 0x7f7f7f},
    {"tab:olive", 0xbcbd22},
    {"tab:cyan", 0x17becf},
};

Color from_rgb(std::uint32_t v, double a = 1.0) {
  return {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0, a};
}

Color lerp_table(const float (*tab)[3], int n, double t) {
  const double x = t * (n - 1);
  const int i = std::min(n - 2, std::max(0, static_cast<int>(std::floor(x))));
  const double f = x - i;
  return {tab[i][0] + f * (tab[i + 1][0] - tab[i][0]), tab[i][1] + f * (tab[i + 1][1] - tab[i][1]),
          tab[i][2] + f * (tab[i + 1][2] - tab[i][2]), 1.0};
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

Color make_color(double r, double g, double b, double a, const std::string& arg) {
  for (double v : {r, g, b, a})
    if (!std::isfinite(v) || v < 0.0 || v > 1.0)
      invalid(arg, "colour channels must be numbers in [0, 1]");
  return {r, g, b, a};
}

Color parse_color(const std::string& spec, const std::string& arg) {
  const std::string s = lower(spec);
  if (!s.empty() && s[0] == '#') {
    const bool ok = (s.size() == 7 || s.size() == 9) &&
                    std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
    if (!ok) invalid(arg, "hex colour must look like '#rrggbb' or '#rrggbbaa', got '" + spec + "'");
    const std::uint32_t v = static_cast<std::uint32_t>(std::stoul(s.substr(1, 6), nullptr, 16));
    const double a = s.size() == 9 ? std::stoul(s.substr(7, 2), nullptr, 16) / 255.0 : 1.0;
    return from_rgb(v, a);
  }
  for (const auto& n : kNamed)
    if (s == lower(n.name)) return from_rgb(n.rgb);
  if (s == "none" || s == "transparent") return {0, 0, 0, 0};
  invalid(arg, "unknown colour '" + spec + "' (use a name such as 'k' or 'red', 'C0'..'C9', '#rrggbb' or an (r, g, b[, a]) tuple)");
}

std::vector<std::pair<std::string, Color>> named_colors() {
  std::vector<std::pair<std::string, Color>> out;
  for (const auto& n : kNamed) out.emplace_back(n.name, from_rgb(n.rgb));
  return out;
}

Colormap parse_colormap(const std::string& name, const std::string& arg) {
  const std::string s = lower(name);
  if (s == "viridis") return Colormap::viridis;
  if (s == "plasma") return Colormap::plasma;
  if (s == "jet") return Colormap::jet;
  if (s == "gray" || s == "grey") return Colormap::gray;
  if (s == "coolwarm") return Colormap::coolwarm;
  invalid(arg, "unknown colour map '" + name + "' (viridis, plasma, jet, gray, coolwarm)");
}

std::string colormap_name(Colormap c) {
  switch (c) {
    case Colormap::viridis: return "viridis";
    case Colormap::plasma: return "plasma";
    case Colormap::jet: return "jet";
    case Colormap::gray: return "gray";
    case Colormap::coolwarm: return "coolwarm";
  }
  return "viridis";
}

std::vector<std::string> colormap_names() { return {"viridis", "plasma", "jet", "gray", "coolwarm"}; }

Color colormap_color(Colormap c, double t) {
  if (std::isnan(t)) return {0, 0, 0, 0};
  t = std::min(1.0, std::max(0.0, t));
  switch (c) {
    case Colormap::viridis: return lerp_table(kViridis, 33, t);
    case Colormap::plasma: return lerp_table(kPlasma, 33, t);
    case Colormap::coolwarm: return lerp_table(kCoolwarm, 33, t);
    case Colormap::gray: return {t, t, t, 1.0};
    case Colormap::jet: {
      // The classic piecewise-linear MATLAB jet.
      auto ramp = [](double x) { return std::min(1.0, std::max(0.0, 1.5 - std::abs(4.0 * x))); };
      return {ramp(t - 0.75), ramp(t - 0.5), ramp(t - 0.25), 1.0};
    }
  }
  return {t, t, t, 1.0};
}

LineStyle parse_line_style(const std::string& s, const std::string& arg) {
  if (s == "solid" || s == "-") return LineStyle::solid;
  if (s == "dashed" || s == "--") return LineStyle::dashed;
  if (s == "dotted" || s == ":") return LineStyle::dotted;
  invalid(arg, "must be 'solid', 'dashed' or 'dotted', got '" + s + "'");
}

MarkerShape parse_marker(const std::string& s, const std::string& arg) {
  if (s == "o") return MarkerShape::circle;
  if (s == "s") return MarkerShape::square;
  if (s == "^") return MarkerShape::triangle;
  if (s == "x") return MarkerShape::cross;
  if (s == "+") return MarkerShape::plus;
  if (s == "*") return MarkerShape::star;
  invalid(arg, "must be one of 'o', 's', '^', 'x', '+', '*', got '" + s + "'");
}

Anchor parse_anchor(const std::string& s, const std::string& arg) {
  if (s == "left") return Anchor::left;
  if (s == "center" || s == "centre") return Anchor::center;
  if (s == "right") return Anchor::right;
  invalid(arg, "must be 'left', 'center' or 'right', got '" + s + "'");
}

LegendLoc parse_legend_loc(const std::string& s, const std::string& arg) {
  if (s == "upper right") return LegendLoc::upper_right;
  if (s == "upper left") return LegendLoc::upper_left;
  if (s == "lower right") return LegendLoc::lower_right;
  if (s == "lower left") return LegendLoc::lower_left;
  if (s == "best") return LegendLoc::best;
  if (s == "outside") return LegendLoc::outside;
  invalid(arg, "must be 'best', 'outside', 'upper right', 'upper left', 'lower right' or 'lower left', got '" +
                   s + "'");
}

Layout parse_layout(const std::string& s, const std::string& arg) {
  if (s == "constrained") return Layout::constrained;
  if (s == "none") return Layout::none;
  invalid(arg, "must be 'constrained' or 'none', got '" + s + "'");
}

}  // namespace render
}  // namespace motionlab

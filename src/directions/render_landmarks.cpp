// Landmark phrases (landmarkPhrase, describe.hpp): what a landmark is, said with its name where the name does not say it.

#include <algorithm>
#include <cctype>
#include <string_view>

#include "hnav/directions/describe.hpp"

namespace hnav::directions {
namespace {

// One kind of landmark: its OSM tag ("key=value", or "key=" for every value of a key), the English noun, and word
// stems in a name that say the kind already (lower case; several languages, accents left out).
struct LandmarkKind {
  std::string_view tag;
  std::string_view noun;
  std::string_view said_by;  ///< stems separated by '|'
};

// clang-format off
const LandmarkKind kLandmarkKinds[] = {
  {"amenity=cafe", "café", "caf|coffee|kaffee|gelat|glace|snack|bar|tea|espresso|eis"},
  {"amenity=restaurant", "restaurant", "restaur|brasserie|pizz|trattoria|bistro|osteria|grill|tavern|gasthaus|"
   "wirtshaus|sushi|burger|kitchen|cantina"},
  {"amenity=fast_food", "snack bar", "snack|burger|pizz|kebab|mcdonald|subway|kfc|quick|imbiss"},
  {"amenity=bar", "bar", "bar|pub|tavern|kneipe|lounge"},
  {"amenity=pub", "pub", "pub|bar|tavern|kneipe|inn"},
  {"amenity=bank", "bank", "bank|banque|banca|sparkasse|caisse|credit|crédit"},
  {"amenity=pharmacy", "pharmacy", "pharm|apothek|farmac"},
  {"amenity=post_office", "post office", "post"},
  {"amenity=bus_station", "bus stop", "bus|station|bahnhof|gare"},
  {"amenity=school", "school", "school|cole|lyc|schule|gymnas|coll|escol|kindergarten"},
  {"amenity=townhall", "town hall", "mairie|rathaus|town hall|ville|ajuntament|comu|comú|gemeinde"},
  {"amenity=police", "police station", "police|polizei|commissariat|gendarmerie|policia"},
  {"amenity=fountain", "fountain", "fontaine|brunnen|fountain|font"},
  {"amenity=theatre", "theatre", "théâtre|theat|teatr"},
  {"amenity=cinema", "cinema", "cinem|kino"},
  {"amenity=library", "library", "biblio|library|bücherei"},
  {"amenity=parking", "car park", "parking|parkhaus|garage|car park|tiefgarage"},
  {"amenity=place_of_worship", "church", "glise|eglise|chapel|church|kirche|cathedral|cathédrale|dom|münster|"
   "basilic|iglesia|capella|esgl|kapelle|mosque|moschee|synagog|temple|sant|saint|st."},
  {"tourism=hotel", "hotel", "hotel|hôtel|hostel|inn|pension|gasthof|residen|résiden"},
  {"tourism=museum", "museum", "mus"},
  {"tourism=artwork", "sculpture", "statue|sculpt|skulptur|denkmal|fountain|brunnen|monument"},
  {"historic=memorial", "memorial", "memorial|mémorial|denkmal|monument|stele|gedenk"},
  {"historic=monument", "monument", "monument|denkmal|memorial|mémorial"},
  {"leisure=park", "park", "park|parc|jardin|garten|garden|square|parque|grün"},
  {"leisure=garden", "garden", "park|parc|jardin|garten|garden|square|parque"},
  {"leisure=playground", "playground", "spielplatz|playground|jeux|parc|park"},
  {"shop=bakery", "bakery", "bäck|back|boulang|bakery|panad|forn|pain|brot|bread"},
  {"shop=supermarket", "supermarket", "market|marché|markt|super|mercat|merca"},
  {"shop=butcher", "butcher's", "metzger|boucher|butcher|carnic|fleisch"},
  {"shop=", "shop", "shop|boutique|store|laden|magasin|tienda|botiga|market|markt"},
};
// clang-format on

// ASCII lower case (bytes of other UTF-8 characters are left as they are).
std::string lowerAscii(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

std::string landmarkPhrase(const Landmark& landmark) {
  if (landmark.famous) return landmark.name;
  const std::string name = lowerAscii(landmark.name);
  for (const LandmarkKind& kind : kLandmarkKinds) {
    const bool matches = kind.tag.ends_with('=') ? landmark.category.starts_with(kind.tag) : landmark.category == kind.tag;
    if (!matches) continue;
    for (std::size_t b = 0; b < kind.said_by.size();) {
      const std::size_t e = std::min(kind.said_by.find('|', b), kind.said_by.size());
      if (name.find(kind.said_by.substr(b, e - b)) != std::string::npos) return landmark.name;
      b = e + 1;
    }
    return "the " + landmark.name + " " + std::string(kind.noun);
  }
  return landmark.name;
}

}  // namespace hnav::directions

// Annotating a raw corpus: every description grounded in its route's MDP, with a picture to check.

#include <cmath>
#include <cstdio>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/directions/annotate.hpp"
#include "hnav/directions/route_picture.hpp"

namespace hnav::directions {

bool AnnotateOptions::isValid(std::string* why) const {
  if (!grounding.isValid(why)) return false;
  if (!(warn_below >= 0.0 && warn_below <= 1.0)) {
    if (why != nullptr) *why = "warn_below must be in [0, 1]";
    return false;
  }
  return true;
}

nlohmann::json AnnotateSummary::toJson() const {
  return {{"descriptions", descriptions}, {"routes", routes}, {"mean_confidence", mean_confidence},
          {"min_confidence", min_confidence}, {"low_confidence", low_confidence}, {"seconds", seconds}};
}

Corpus annotateCorpus(const Corpus& corpus, const AnnotateOptions& options, AnnotateSummary* summary,
                      Progress* progress) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("annotate options", why);
  Stopwatch watch;
  GroundedCorpus g;
  Corpus out;
  AnnotateSummary s;
  if (!options.picture_dir.empty()) ensureDirectory(options.picture_dir);
  for (std::size_t k = 0; k < corpus.entries.size(); ++k) {
    if (progress != nullptr) progress->update(static_cast<double>(k) / corpus.entries.size(), "annotating");
    CorpusEntry e = corpus.entries[k];
    const int m = g.addRoute(e.route);
    const InstructionMdp& mdp = g.mdps[m];
    const WalkingMap& map = *g.mdp_maps[m];
    const Grounding grounding = groundText(map, mdp, e.text, options.grounding);
    e.actions.clear();
    for (const int a : grounding.actions) e.actions.push_back(mdp.actions()[a].instruction.toJson());
    e.grounding = grounding.toJson(mdp);
    if (e.origin.empty()) e.origin = "human";
    if (!options.picture_dir.empty()) {
      std::vector<NumberedInstruction> numbered;
      for (const GroundedInstruction& gi : grounding.instructions) {
        const Instruction& in = mdp.actions()[gi.action].instruction;
        char conf[32];
        std::snprintf(conf, sizeof conf, " [%.2f]", gi.confidence);
        NumberedInstruction n{in.to, (gi.snippet.empty() ? "(no text)" : gi.snippet) + conf, {}};
        for (const int l : {in.anchor_landmark, in.passing_landmark, in.heading_landmark, in.start_landmark}) {
          if (l >= 0) n.landmarks.push_back(l);
        }
        numbered.push_back(std::move(n));
      }
      char title[160];
      std::snprintf(title, sizeof title, "%s: confidence %.2f, %zu instructions", e.id.empty() ? ("description " + std::to_string(k)).c_str() : e.id.c_str(),
                    grounding.confidence, grounding.instructions.size());
      const std::string stem = "grounding_" + (e.id.empty() ? std::to_string(k) : e.id);
      saveRoutePictures(map, mdp.route(), numbered, options.picture_dir / (stem + ".png"),
                        options.picture_dir / (stem + ".svg"), 900, title);
    }
    s.mean_confidence += grounding.confidence;
    s.min_confidence = std::min(s.min_confidence, grounding.confidence);
    s.low_confidence += grounding.confidence < options.warn_below ? 1 : 0;
    out.entries.push_back(std::move(e));
  }
  s.descriptions = static_cast<int>(out.entries.size());
  s.routes = static_cast<int>(g.mdps.size());
  if (s.descriptions > 0) s.mean_confidence /= s.descriptions;
  s.seconds = watch.wallSeconds();
  if (summary != nullptr) *summary = s;
  return out;
}

}  // namespace hnav::directions

// The SSO inspector's model of one element (the paper's Figures 1-2): its corners as the engine
// deforms them, in xy for a planar mesh and in the element's own plane for a surface (as
// element_quality measures it, so its q before is the quality `meshsmooth stats` reports), and
// one SSO of them under the document's options. GL-free: the panel draws it, `print inspector`
// writes it, tests check it.
#pragma once
#include <cstddef>
#include <string>

#include "app/studio/document.h"
#include "core/planar/sso.h"

namespace meshsmooth::studio {

struct InspectedElement {
  size_t element = 0;
  double sigma = 0;  ///< the stretch scale in effect (eq. 4)
  /// Input, stretched and shrunk corners with lambda, k and q before/after. On a surface the
  /// corners are in the element's own plane seen from its loaded normal: a flipped element is
  /// mirrored there, runs clockwise and scores <= 0, as in the statistics.
  ElementDeformation deformation;
};

/// One SSO of element e (< doc.mesh().num_elements()) under the document's metric and options.
/// A degenerate surface element (zero normal) has all its corners at its centroid.
/// Cost O(element size).
InspectedElement inspect_element(const Document& doc, size_t e);

/// One JSON line: {"element", "nodes", "q_before", "q_after", "lambda", "k", "sigma", "metric"}.
std::string inspected_json(const Document& doc, const InspectedElement& inspected);

}  // namespace meshsmooth::studio

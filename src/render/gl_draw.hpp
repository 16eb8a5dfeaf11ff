// stage two for 2-D pictures: an OSMesa context draws a DrawList's shapes (rects, lines,
// discs); the texts are left to a cairo canvas over the finished image
#pragma once

#include "render/draw_list.hpp"
#include "render/osmesa_context.hpp"

namespace swarmnav::render {

// the shapes of `list` into `context` (resized lists are refused: the context's size is the
// picture's), read back as an image
Image draw_shapes(OsmesaContext& context, const DrawList& list);

// the whole picture: the shapes by GL, then the texts by a cairo canvas over them
Image draw_picture(OsmesaContext& context, const DrawList& list);

}  // namespace swarmnav::render

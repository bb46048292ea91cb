// SPDX-License-Identifier: GPL-3.0-or-later
// Orthographic silhouettes, for poly-postors (thesis Section 7.6): a poly-postor is a set of
// planes, each carrying as its alpha the model's orthographic silhouette along the plane's
// normal. These functions rasterise a mesh's silhouette into a binary mask, compute what such a
// set of textured planes covers when seen from any direction, and compare masks (intersection
// over union), so that planes can be added until the poly-postor's silhouette matches the
// model's.
//
// Conventions. A MaskFrame is a rectangle of square pixels in 3D. Pixel (row r, column c) has its
// centre at origin + (c + ½)·s·x_axis + (r + ½)·s·y_axis: row 0 is the BOTTOM row, as in
// Blender's images. normal = x_axis × y_axis points towards the viewer: an orthographic camera
// whose local X, Y, Z are x_axis, y_axis, normal sees exactly the frame (Blender's cameras look
// along their local −Z). A pixel is covered when its centre is (point sampling).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <vector>

#include "planar_sections/mesh/mesh.hpp"
#include "planar_sections/planes/plane.hpp"

namespace planar_sections {

/// A binary image, height × width, row-major, row 0 at the bottom; 1 = covered, 0 = not.
using Mask = Eigen::Array<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct MaskFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< the lower-left corner of pixel (0, 0)
  Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX();  ///< unit, along the columns
  Eigen::Vector3d y_axis = Eigen::Vector3d::UnitY();  ///< unit, along the rows, ⟂ x_axis
  double pixel_size = 1.0;                            ///< side of a pixel (model units)
  int width = 0;                                      ///< columns
  int height = 0;                                     ///< rows

  Eigen::Vector3d normal() const { return x_axis.cross(y_axis); }
  /// The frame's centre (a point on its plane).
  Eigen::Vector3d center() const {
    return origin + 0.5 * pixel_size * (width * x_axis + height * y_axis);
  }
  /// Centre of pixel (row, col).
  Eigen::Vector3d pixel_center(int row, int col) const {
    return origin + pixel_size * ((col + 0.5) * x_axis + (row + 0.5) * y_axis);
  }
};

/// Throws Error(InvalidArgument) when the frame has no pixels, a non-positive or non-finite
/// pixel size, non-finite or non-orthonormal axes.
void validate_frame(const MaskFrame& frame);

/// A square frame of resolution × resolution pixels in `plane` (its axes as x and y, its origin
/// on the frame's plane) whose square covers the orthographic projection of the mesh along the
/// plane's normal, centred on it, with `margin` × the projection's larger side added on every
/// side. The pixel size is the square's side / resolution.
/// Throws Error(InvalidArgument) for a resolution < 1 or a negative/non-finite margin,
/// Error(EmptyMesh …) for an invalid mesh.
MaskFrame fit_frame(const Mesh& mesh, const Plane& plane, int resolution, double margin = 0.05);

/// The frame of an orthographic view from `toward_viewer` (the direction from the model to the
/// viewer; the camera looks along −toward_viewer): x_axis = normalize(up × toward_viewer) (the
/// screen's right), y_axis = toward_viewer × x_axis (its up; a view along `up` takes world X as
/// its right), through the centre of `points`' bounding box, a square covering their projection
/// with the margin as in fit_frame. Throws Error(InvalidArgument) for an empty point set, a zero
/// or non-finite direction, resolution < 1.
MaskFrame view_frame(const Vertices& points, const Eigen::Vector3d& toward_viewer, int resolution,
                     double margin = 0.05, const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// The mesh's orthographic silhouette along the frame's normal: a pixel is 1 when its centre's
/// line along the normal meets a triangle (triangles seen edge-on cover nothing; their
/// neighbours do). Orientation does not matter.
Mask rasterize_silhouette(const Mesh& mesh, const MaskFrame& frame);

/// The silhouette of the part of the mesh's solid within `depth` of the frame's plane (the slab
/// |normal · (x − origin)| ≤ depth): a pixel is 1 when its centre's line along the normal is
/// inside the solid somewhere in the slab (inside = between the 1st and 2nd, 3rd and 4th, …
/// surface crossings along the line) or crosses the surface in it (so open meshes still show).
/// depth = infinity gives rasterize_silhouette. Throws Error(InvalidArgument) for depth < 0 or NaN.
Mask rasterize_slab_silhouette(const Mesh& mesh, const MaskFrame& frame, double depth);

/// One textured plane of a poly-postor: the mask laid out on its frame (alpha 1 where set).
struct SilhouetteLayer {
  MaskFrame frame;
  Mask mask;  ///< frame.height × frame.width
};

/// What a set of layers covers in an orthographic view: view pixel p is 1 when the line through
/// its centre along the view's normal meets some layer at a pixel whose mask is 1 (nearest
/// pixel). A layer seen edge-on (|n_layer · n_view| < 1e-9) covers nothing. Throws
/// Error(InvalidArgument) for a mask whose size differs from its frame or an invalid frame.
Mask layered_silhouette(const std::vector<SilhouetteLayer>& layers, const MaskFrame& view);

/// |a ∧ b| / |a ∨ b|; 1 for two empty masks. Throws Error(InvalidArgument) for different sizes.
double mask_iou(const Mask& a, const Mask& b);

/// Number of set pixels.
long mask_area(const Mask& mask);

/// `count` directions towards the viewer around `up` (world Z by default): azimuths
/// 360°·k/count from world X (about up, counter-clockwise), at `elevation_deg` above the
/// horizontal. Throws Error(InvalidArgument) for count < 1.
std::vector<Eigen::Vector3d> orbit_directions(int count = 8, double elevation_deg = 15.0,
                                              const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

struct SilhouetteMatchOptions {
  int layer_resolution = 256;  ///< each plane's mask (the texture's size)
  int view_resolution = 128;   ///< each comparison view
  double margin = 0.05;        ///< of every frame (fit_frame, view_frame)
  /// Each layer shows the solid within this distance of its plane (rasterize_slab_silhouette);
  /// infinity (default) = the whole model, the thesis's orthographic texture.
  double depth = std::numeric_limits<double>::infinity();
  /// Views (towards the viewer); empty = orbit_directions(8, 15°).
  std::vector<Eigen::Vector3d> views;
};

struct SilhouetteMatch {
  std::vector<SilhouetteLayer> layers;   ///< one per plane: fit_frame + rasterize_slab_silhouette
  std::vector<MaskFrame> view_frames;    ///< one per view, covering the model and every layer
  std::vector<Eigen::Vector3d> views;    ///< the view directions used
  std::vector<double> iou;               ///< per view: poly-postor against model silhouette
  double mean_iou = 0.0;
  double min_iou = 0.0;
};

/// How well the poly-postor of `planes` (each with the model's silhouette along its normal as
/// alpha) reproduces the model's silhouette: per view the IoU of layered_silhouette against
/// rasterize_silhouette of the mesh, in a view frame covering the model and all set layer
/// pixels. No planes: every IoU is 0. Throws as fit_frame / view_frame.
SilhouetteMatch match_silhouettes(const Mesh& mesh, const std::vector<Plane>& planes,
                                  const SilhouetteMatchOptions& options = {});

}  // namespace planar_sections

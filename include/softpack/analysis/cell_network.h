#pragma once

#include <softpack/analysis/contact_network.h>
#include <softpack/analysis/packing_metrics.h>
#include <softpack/analysis/periodic_box.h>

#include <array>
#include <vector>

namespace softpack
{
  /** @brief What decides which contacts make the network of cells (SPEC §4). */
  struct CellNetworkOptions
  {
    /** A contact bears force if its normal force exceeds this multiple of the mean normal force
     * (the mean over contacts with a positive normal force). */
    double relative_force_threshold = 0.0;
    PeriodicBox periodic;
  };

  /**
   * @brief The contact network as a planar graph and its faces (SPEC §4).
   *
   * Vertices are the non-rattlers that remain after dangling chains are pruned; edges their
   * force-bearing body–body contacts. Wall contacts are kept apart: they only mark which faces
   * touch a wall. The rotation system is the angular order of each particle's contact points
   * around its centroid; Boost.Graph's planar_face_traversal enumerates the faces.
   */
  struct CellNetwork
  {
    struct Edge
    {
      unsigned int a, b;    // bodies
      unsigned int contact; // index into ContactNetwork::contacts
      Vector2      point;   // contact point
    };

    /** A face in anticlockwise order: polygon[k] is the point of edges[k]; particles[k] lies
     * between edges[k] and edges[k+1]. For a periodic box the polygon is unwrapped. */
    struct Face
    {
      std::vector<unsigned int> edges, particles;
      std::vector<Vector2>      polygon;
      double signed_area  = 0;     // > 0 for a bounded face, < 0 for the outer face
      bool   touches_wall = false;
      int    cell         = -1;    // index into cells, -1 if not a cell
    };

    struct Cell
    {
      unsigned int face;
      unsigned int order;   // n: particles around it
      double       area;    // of the polygon of contact points
      Vector2      centroid; // mean of its contact points (ρ_c)
    };

    std::vector<Edge>         edges;
    std::vector<Face>         faces;
    std::vector<Cell>         cells;
    std::vector<std::array<int, 2>> edge_faces; // the faces on the two sides of each edge
    std::vector<char>         in_graph;        // per body: a vertex of the face graph
    std::vector<Vector2>      contact_mean;    // ρ_g per body: mean of its force-bearing contact points
    std::vector<std::vector<unsigned int>> bearing_contacts; // per body: force-bearing contacts
    unsigned int n_vertices = 0, n_components = 0, n_pruned = 0, n_wall_contacts = 0;
    double       absolute_force_threshold = 0;
    PeriodicBox  periodic;
    PackingMetrics metrics; // φ, rattlers, z̄, η of the same threshold

    /** V − E + F − (1 + components) on the plane, V − E + F on the torus: 0 for a planar embedding. */
    long euler_characteristic_defect() const;

    /** Area of the region the cells' quadrons cover, from its boundary alone: the polygons
     * q → ρ_g → q' along every face that is not a cell (the box area on a torus). */
    double region_area() const;
  };

  CellNetwork build_cell_network(const ContactNetwork &network, const CellNetworkOptions &options = {});

  /** Signed (shoelace) area of a polygon, positive when anticlockwise. */
  double signed_polygon_area(const std::vector<Vector2> &polygon);
} // namespace softpack

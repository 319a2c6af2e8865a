#include <softpack/analysis/cell_network.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/planar_face_traversal.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>

namespace softpack
{
  namespace
  {
    using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                        boost::property<boost::edge_index_t, std::size_t>>;
    using GraphEdge = boost::graph_traits<Graph>::edge_descriptor;

    constexpr double two_pi = 2 * M_PI;

    /** Angle swept anticlockwise from direction a to direction b, in [0, 2π). */
    double anticlockwise_angle(const Vector2 &a, const Vector2 &b)
    {
      const double t = std::atan2(cross(a, b), a[0] * b[0] + a[1] * b[1]);
      return t < 0 ? t + two_pi : t;
    }

    /** Collects each face as Boost walks it: v0, e0, v1, e1, … with e_k joining v_k and v_{k+1}. */
    struct FaceCollector : public boost::planar_face_traversal_visitor
    {
      const Graph &graph;
      std::vector<std::vector<std::size_t>> vertices, edges;

      explicit FaceCollector(const Graph &g)
        : graph(g)
      {}
      void begin_face()
      {
        vertices.emplace_back();
        edges.emplace_back();
      }
      void next_vertex(const std::size_t v) { vertices.back().push_back(v); }
      void next_edge(const GraphEdge &e) { edges.back().push_back(boost::get(boost::edge_index, graph, e)); }
    };
  } // namespace

  double signed_polygon_area(const std::vector<Vector2> &p)
  {
    double twice = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      twice += cross(p[k], p[(k + 1) % p.size()]);
    return 0.5 * twice;
  }

  long CellNetwork::euler_characteristic_defect() const
  {
    const long chi = long(n_vertices) - long(edges.size()) + long(faces.size());
    return periodic.enabled ? chi : chi - 1 - long(n_components);
  }

  double CellNetwork::region_area() const
  {
    double area = periodic.enabled ? periodic.area() : 0.0;
    for (const auto &f : faces)
      {
        if (f.cell >= 0)
          continue;
        // The boundary of the quadrons along this face: q_k → ρ_{g_k} → q_{k+1}.
        std::vector<Vector2> outline;
        for (std::size_t k = 0; k < f.particles.size(); ++k)
          {
            const Vector2 &q = f.polygon[k];
            outline.push_back(q);
            outline.push_back(q + periodic.difference(contact_mean[f.particles[k]], q));
          }
        area -= signed_polygon_area(outline);
      }
    return area;
  }

  CellNetwork build_cell_network(const ContactNetwork &net, const CellNetworkOptions &options)
  {
    CellNetwork cn;
    cn.periodic = options.periodic;
    const auto &box = options.periodic;
    const std::size_t n_bodies = net.bodies.size();
    auto centre = [&](const unsigned int b) { return Vector2{{net.bodies[b].x, net.bodies[b].y}}; };

    // The threshold is relative to the mean force, so it means the same at any pressure.
    double sum = 0;
    unsigned long n_loaded = 0;
    for (const auto &c : net.contacts)
      if (c.normal_force > 0)
        {
          sum += c.normal_force;
          ++n_loaded;
        }
    cn.absolute_force_threshold = n_loaded ? options.relative_force_threshold * sum / n_loaded : 0;
    cn.metrics = compute_packing_metrics(net, cn.absolute_force_threshold);
    const auto &rattler = cn.metrics.rattler;

    // Force-bearing contacts among non-rattlers; ρ_g from all of them, walls included.
    cn.bearing_contacts.assign(n_bodies, {});
    std::vector<std::vector<Vector2>> wall_directions(n_bodies);
    for (unsigned int k = 0; k < net.contacts.size(); ++k)
      {
        const auto &c = net.contacts[k];
        if (c.normal_force <= cn.absolute_force_threshold || rattler[c.i] || (c.j >= 0 && rattler[c.j]))
          continue;
        const Vector2 q{{c.x, c.y}};
        cn.bearing_contacts[c.i].push_back(k);
        if (c.j >= 0)
          {
            cn.bearing_contacts[c.j].push_back(k);
            cn.edges.push_back({unsigned(c.i), unsigned(c.j), k, q});
          }
        else
          {
            wall_directions[c.i].push_back(box.difference(q, centre(c.i)));
            ++cn.n_wall_contacts;
          }
      }
    cn.contact_mean.assign(n_bodies, Vector2{{0, 0}});
    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        const auto &list = cn.bearing_contacts[b];
        Vector2 mean{{0, 0}};
        for (const auto k : list)
          mean = mean + box.difference({{net.contacts[k].x, net.contacts[k].y}}, centre(b));
        cn.contact_mean[b] = list.empty() ? centre(b) : centre(b) + (1.0 / list.size()) * mean;
      }

    // Prune dangling chains: a vertex with fewer than two edges bounds no face. A pruned chain
    // that reached a wall leaves a wall direction on the vertex it hung from, so the face it
    // ran into still counts as touching that wall.
    std::vector<std::vector<unsigned int>> incident(n_bodies);
    for (unsigned int e = 0; e < cn.edges.size(); ++e)
      {
        incident[cn.edges[e].a].push_back(e);
        incident[cn.edges[e].b].push_back(e);
      }
    std::vector<char>         edge_alive(cn.edges.size(), 1);
    std::vector<unsigned int> degree(n_bodies);
    std::vector<char>         alive(n_bodies, 0);
    std::vector<unsigned int> queue;
    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        degree[b] = incident[b].size();
        alive[b]  = !rattler[b];
        if (alive[b] && degree[b] < 2)
          queue.push_back(b);
      }
    while (!queue.empty())
      {
        const unsigned int v = queue.back();
        queue.pop_back();
        if (!alive[v])
          continue;
        alive[v] = 0;
        ++cn.n_pruned;
        for (const auto e : incident[v])
          if (edge_alive[e])
            {
              edge_alive[e]      = 0;
              const unsigned int u = cn.edges[e].a == v ? cn.edges[e].b : cn.edges[e].a;
              if (!wall_directions[v].empty())
                wall_directions[u].push_back(box.difference(cn.edges[e].point, centre(u)));
              if (--degree[u] < 2)
                queue.push_back(u);
            }
      }
    {
      std::vector<CellNetwork::Edge> kept;
      for (unsigned int e = 0; e < cn.edges.size(); ++e)
        if (edge_alive[e])
          kept.push_back(cn.edges[e]);
      cn.edges.swap(kept);
    }
    cn.in_graph = alive;

    // The graph for Boost: vertices renumbered, edge_index = position in cn.edges.
    std::vector<int>          vertex_of(n_bodies, -1);
    std::vector<unsigned int> body_of;
    for (unsigned int b = 0; b < n_bodies; ++b)
      if (alive[b])
        {
          vertex_of[b] = body_of.size();
          body_of.push_back(b);
        }
    cn.n_vertices = body_of.size();
    Graph graph(body_of.size());
    std::vector<std::vector<std::pair<double, GraphEdge>>> around(body_of.size());
    for (std::size_t e = 0; e < cn.edges.size(); ++e)
      {
        const auto &edge = cn.edges[e];
        const auto  ge   = boost::add_edge(vertex_of[edge.a], vertex_of[edge.b], e, graph).first;
        for (const unsigned int b : {edge.a, edge.b})
          {
            const Vector2 d = box.difference(edge.point, centre(b));
            around[vertex_of[b]].emplace_back(std::atan2(d[1], d[0]), ge);
          }
      }
    // The rotation system: each vertex's edges anticlockwise by the angle of their contact point.
    std::vector<std::vector<GraphEdge>> embedding(body_of.size());
    for (std::size_t v = 0; v < body_of.size(); ++v)
      {
        std::stable_sort(around[v].begin(), around[v].end(),
                         [](const auto &x, const auto &y) { return x.first < y.first; });
        for (const auto &a : around[v])
          embedding[v].push_back(a.second);
      }
    FaceCollector collector(graph);
    boost::planar_face_traversal(graph, &embedding[0], collector, boost::get(boost::edge_index, graph));

    {
      std::vector<int> component(body_of.size());
      cn.n_components = body_of.empty() ? 0 : boost::connected_components(graph, &component[0]);
    }

    // With an anticlockwise rotation system Boost walks each face with the face on its right:
    // at v_k it turns anticlockwise from e_{k-1} to e_k, sweeping the face's corner. Faces are
    // stored reversed, anticlockwise, so that bounded faces have a positive area.
    cn.edge_faces.assign(cn.edges.size(), {{-1, -1}});
    for (std::size_t f = 0; f < collector.vertices.size(); ++f)
      {
        const auto &vs = collector.vertices[f];
        const auto &es = collector.edges[f];
        const std::size_t n = es.size();
        CellNetwork::Face face;
        for (std::size_t k = 0; k < n; ++k)
          {
            const unsigned int g     = body_of[vs[k]];
            const Vector2      d_in  = box.difference(cn.edges[es[(k + n - 1) % n]].point, centre(g));
            const Vector2      d_out = box.difference(cn.edges[es[k]].point, centre(g));
            double             gap   = anticlockwise_angle(d_in, d_out);
            if (gap == 0)
              gap = two_pi;
            for (const auto &w : wall_directions[g])
              {
                const double a = anticlockwise_angle(d_in, w);
                face.touches_wall |= (a > 0 && a < gap);
              }
          }
        for (std::size_t k = 0; k < n; ++k)
          {
            face.edges.push_back(es[n - 1 - k]);
            face.particles.push_back(body_of[vs[n - 1 - k]]);
          }
        // Unwrapped: consecutive contact points of one particle, joined through its centroid.
        face.polygon.push_back(cn.edges[face.edges[0]].point);
        for (std::size_t k = 0; k + 1 < n; ++k)
          {
            const Vector2 c = centre(face.particles[k]);
            face.polygon.push_back(face.polygon[k] + box.difference(cn.edges[face.edges[k + 1]].point, c) -
                                   box.difference(cn.edges[face.edges[k]].point, c));
          }
        face.signed_area = signed_polygon_area(face.polygon);
        for (std::size_t k = 0; k < n; ++k)
          {
            auto &slot = cn.edge_faces[face.edges[k]];
            (slot[0] < 0 ? slot[0] : slot[1]) = f;
          }
        if (face.signed_area > 0 && !face.touches_wall && n >= 3)
          {
            Vector2 mean{{0, 0}};
            for (const auto &p : face.polygon)
              mean = mean + p;
            face.cell = cn.cells.size();
            cn.cells.push_back({unsigned(f), unsigned(n), face.signed_area, (1.0 / n) * mean});
          }
        cn.faces.push_back(std::move(face));
      }
    return cn;
  }
} // namespace softpack

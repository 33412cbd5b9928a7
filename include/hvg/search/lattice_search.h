// The one search loop of A*, weighted A* and JPS (warthog-core style): the open list, the stamped
// node memory and the lattice tables are shared types; what differs is the expansion policy, a
// template parameter so that the inner loop stays inlined. See docs/search.md.
#pragma once

#include <chrono>
#include <cstdint>

#include "hvg/domain/grid.h"
#include "hvg/domain/lattice_moves.h"
#include "hvg/search/grid_search.h"
#include "hvg/search/lattice.h"
#include "hvg/search/node_memory.h"
#include "hvg/search/open_list.h"

namespace hvg::search_detail {

/// A node's cost so far, as exact octile counts.
struct OctileCost {
  int32_t gs;  ///< straight moves
  int32_t gd;  ///< diagonal moves
};
/// The node of A*, weighted A* and JPS (8 bytes with its stamp word). Its cost lives in its
/// open-list entry while it is open and is never read once it is closed, so the one field is,
/// while open, where its entry is in the open list and, once closed, the node its g came from
/// (the popped entry's parent; JPS walks these back, A* reads its parents from the tags).
struct LatticeNode {
  uint32_t heap;  ///< open: position in the open list; closed: the parent node
};
using LatticeNodes = StampedNodes<LatticeNode>;

/// Tag of a start node (the direction a node was entered by is 0..7).
constexpr uint8_t kStartTag = 8;
/// runLatticeSearch's answers besides the goal's node.
constexpr uint32_t kUnreachable = UINT32_MAX;
constexpr uint32_t kCountsTooLarge = UINT32_MAX - 1;  ///< Entry::kCountLimit was exceeded

/// What every lattice search does first: checks both endpoints (hvg::Error naming the search),
/// builds the tables, resizes the node memory and calls alsoBuild() (a search's own per-map
/// tables) if they are stale (first query, or the grid changed; result.tableMicros says how
/// long it took), and answers start == goal. Returns true if the query is answered.
template <class Nodes, class AlsoBuild>
bool beginLatticeQuery(const Grid& grid, LatticeTables& tables, Nodes& nodes, const Vertex& start,
                       const Vertex& goal, const char* searchName, SearchResult& result,
                       AlsoBuild&& alsoBuild) {
  checkEndpoint(grid, start, "start", searchName);
  checkEndpoint(grid, goal, "goal", searchName);
  if (tables.stale(grid)) {
    const auto t0 = std::chrono::steady_clock::now();
    tables.refresh(grid);
    nodes.resize(tables.nodeCount());
    alsoBuild();
    result.tableMicros =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  if (!(start == goal)) return false;
  result.found = true;
  result.path = {start};
  return true;
}

/// beginLatticeQuery for a search without tables of its own.
template <class Nodes>
bool beginLatticeQuery(const Grid& grid, LatticeTables& tables, Nodes& nodes, const Vertex& start,
                       const Vertex& goal, const char* searchName, SearchResult& result) {
  return beginLatticeQuery(grid, tables, nodes, start, goal, searchName, result, [] {});
}

/// Runs A* on the nodes the expansion policy generates: pops the best open node, closes it
/// (keeping the entry's parent in its slot), stops at the goal vertex, and lets the policy offer
/// successors. An improved open node is moved up in the open list, never pushed twice. A node's
/// cost is read from its entry (Entry has the int32 fields gs and gd).
///
/// Expansion provides
///   template <class Relax> void start(uint32_t v, Relax& relax);   // the start node(s)
///   template <class Relax> void expand(uint32_t node, uint32_t v, int x, int y, OctileCost g,
///                                      uint8_t tag, Relax& relax);
/// and calls relax(node, gs, gd, tag, x, y, parent) for each successor (x, y) of node: the
/// successor is opened (or improved) if it is not closed and strictly shorter than before.
/// Returns the goal's node (result.length set), kUnreachable, or kCountsTooLarge if a cost
/// reached Entry::kCountLimit (the caller then reruns with an entry type without that limit).
/// When \p stop fires it returns kUnreachable with result.stopped set.
template <class Entry, class Expansion>
uint32_t runLatticeSearch(Expansion& expansion, const LatticeTables& tables, LatticeNodes& nodes,
                          IndexedOpenList<Entry>& open, const Vertex& start, const Vertex& goal,
                          double weight, SearchResult& result, const StopCondition& stop) {
  nodes.nextQuery();
  open.clear();
  const uint32_t row = static_cast<uint32_t>(tables.width + 1);
  bool tooLarge = false;
  auto relax = [&](uint32_t id, int32_t gs, int32_t gd, uint8_t tag, int x, int y,
                   uint32_t parent) {
    if (nodes.isClosed(id)) return;
    const bool isOpen = nodes.isOpen(id);
    if (isOpen) {
      const Entry& current = open.at(nodes[id].heap);
      if (compareOctile({gs, gd}, {current.gs, current.gd}) >= 0) return;
    }
    const OctileLength h = octileDistance(Vertex{x, y}, goal);
    if constexpr (Entry::kCountLimit < INT32_MAX)  // a power of two
      tooLarge |= ((gs | gd | h.straight | h.diagonal) & ~int64_t{Entry::kCountLimit - 1}) != 0;
    nodes.setOpen(id, tag);
    const Entry e = Entry::make(gs, gd, h, weight, id, parent);
    if (isOpen)
      open.update(e, nodes);
    else
      open.push(e, nodes);
    ++result.generated;
  };
  expansion.start(tables.index(start.x, start.y), relax);
  while (!open.empty()) {
    if (tooLarge) return kCountsTooLarge;
    if (stop.poll(256)) {
      result.stopped = true;
      return kUnreachable;
    }
    const Entry top = open.pop(nodes);
    nodes.setClosed(top.node);
    nodes[top.node].heap = top.parent;
    ++result.expanded;
    const uint32_t v = tables.vertexOf(top.node);
    const int x = static_cast<int>(v % row);
    const int y = static_cast<int>(v / row);
    if (x == goal.x && y == goal.y) {
      result.length = OctileLength{top.gs, top.gd}.value();
      return top.node;
    }
    expansion.expand(top.node, v, x, y, OctileCost{top.gs, top.gd}, nodes.tag(top.node), relax);
  }
  return tooLarge ? kCountsTooLarge : kUnreachable;
}

/// The open lists of an exact octile search (A*, JPS): doubles while the counts allow
/// (BoundedOctileEntry; tests pass one with a smaller limit), exact counts otherwise.
template <class Bounded = BoundedOctileEntry>
struct OctileOpenLists {
  IndexedOpenList<Bounded> bounded;
  IndexedOpenList<OctileEntry> exact;
};

/// runLatticeSearch with exact octile f: with BoundedOctileEntry, rerun with OctileEntry if a
/// count of g or h reaches its limit. The two give the same expansions wherever both apply; the
/// rerun only costs time (maps of millions of cells whose paths are millions of moves).
template <class Expansion, class Bounded>
uint32_t runOctileSearch(Expansion& expansion, const LatticeTables& tables, LatticeNodes& nodes,
                         OctileOpenLists<Bounded>& open, const Vertex& start, const Vertex& goal,
                         SearchResult& result, const StopCondition& stop) {
  const uint32_t found =
      runLatticeSearch(expansion, tables, nodes, open.bounded, start, goal, 1.0, result, stop);
  if (found != kCountsTooLarge) return found;
  result.expanded = 0;
  result.generated = 0;
  return runLatticeSearch(expansion, tables, nodes, open.exact, start, goal, 1.0, result, stop);
}

/// A*'s successors: every allowed move of the node's wedge that keeps the pinch-wedge rule. The
/// parent is implied by the tag (the direction the node was entered by), so it is not stored.
struct LatticeExpansion {
  const LatticeTables& tables;
  int64_t offset[8];

  explicit LatticeExpansion(const LatticeTables& t) : tables(t) {
    const int64_t row = t.width + 1;
    for (int d = 0; d < 8; ++d) offset[d] = kDirX[d] + kDirY[d] * row;
  }

  template <class Relax>
  void start(uint32_t s, Relax& relax) {
    const int x = static_cast<int>(s % static_cast<uint32_t>(tables.width + 1));
    const int y = static_cast<int>(s / static_cast<uint32_t>(tables.width + 1));
    const int wedges = isPinchMask(tables.mask[s]) ? 2 : 1;
    for (int w = 0; w < wedges; ++w) {
      const uint32_t id = tables.node(s, w);
      relax(id, 0, 0, kStartTag, x, y, id);
    }
  }

  template <class Relax>
  void expand(uint32_t node, uint32_t v, int x, int y, OctileCost g, uint8_t tag, Relax& relax) {
    const uint8_t m = tables.mask[v];
    const bool pinch = isPinchMask(m);
    const int wedge = tables.wedgeOf(node);
    const uint8_t moves = tables.moves(v);
    for (int d = 0; d < 8; ++d) {
      if (!(moves & (1U << d))) continue;
      if (pinch) {
        if (pinchWedge(m, kDirX[d], kDirY[d]) != wedge) continue;
        if (tag != kStartTag && !turnAllowed(m, tag, d)) continue;
      }
      const uint32_t u = v + static_cast<uint32_t>(offset[d]);
      const uint8_t um = tables.mask[u];
      const uint32_t id = isPinchMask(um) && arrivalWedge(um, d) == 1 ? tables.node(u, 1) : u;
      const int32_t diagonal = d & 1;
      relax(id, g.gs + 1 - diagonal, g.gd + diagonal, static_cast<uint8_t>(d), x + kDirX[d],
            y + kDirY[d], node);
    }
  }

  /// The node a path through `node` came from (node must not be a start node).
  uint32_t parentOf(uint32_t node, uint8_t tag) const {
    const uint32_t v = tables.vertexOf(node);
    const uint32_t pv = v - static_cast<uint32_t>(offset[tag]);
    const uint8_t pm = tables.mask[pv];
    return isPinchMask(pm) && pinchWedge(pm, kDirX[tag], kDirY[tag]) == 1 ? tables.node(pv, 1) : pv;
  }
};

}  // namespace hvg::search_detail

//! Where the robot is: at a node, or part-way along an edge. The robot may
//! turn back mid-edge (Pepper's base is holonomic), so the distance to a
//! node is the shorter way out of the edge.

use crate::graph::Graph;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Position {
    Node(usize),
    /// On the edge a–b, `from_a` along it from a (0 < from_a < length).
    Edge {
        a: usize,
        b: usize,
        from_a: f64,
    },
}

impl Position {
    /// Shortest travel distance from here to node `to`.
    pub fn distance_to(&self, graph: &Graph, to: usize) -> f64 {
        match *self {
            Position::Node(n) => graph.distance(n, to),
            Position::Edge { a, b, from_a } => {
                let len = graph.edge(a, b).expect("position on an existing edge");
                (from_a + graph.distance(a, to)).min(len - from_a + graph.distance(b, to))
            }
        }
    }

    /// Move `dist` along a shortest path to `to`. Returns the new position
    /// and the distance actually travelled (less than `dist` only on arrival).
    pub fn advance(self, graph: &Graph, to: usize, dist: f64) -> (Position, f64) {
        let mut pos = self;
        let mut left = dist;
        loop {
            // The next node to head for and how far it is.
            let (from, hop, gap) = match pos {
                Position::Node(n) if n == to => return (pos, dist - left),
                Position::Node(n) => {
                    let h = graph.next_hop(n, to);
                    (n, h, graph.edge(n, h).expect("next hop is a neighbour"))
                }
                Position::Edge { a, b, from_a } => {
                    let len = graph.edge(a, b).expect("position on an existing edge");
                    if from_a + graph.distance(a, to) <= len - from_a + graph.distance(b, to) {
                        (b, a, from_a)
                    } else {
                        (a, b, len - from_a)
                    }
                }
            };
            if left >= gap {
                left -= gap;
                pos = Position::Node(hop);
                continue;
            }
            // Stop part-way: express the point on the edge from..hop.
            let len = graph.edge(from, hop).expect("edge exists");
            let travelled_from_from = len - gap + left;
            pos = Position::Edge { a: from, b: hop, from_a: travelled_from_from };
            return (pos.normalised(graph), dist);
        }
    }

    /// Snap positions that are (numerically) at an end of their edge.
    pub fn normalised(self, graph: &Graph) -> Position {
        match self {
            Position::Edge { a, b, from_a } => {
                let len = graph.edge(a, b).expect("edge exists");
                let eps = 1e-9 * len.max(1.0);
                if from_a <= eps {
                    Position::Node(a)
                } else if from_a >= len - eps {
                    Position::Node(b)
                } else {
                    self
                }
            }
            p => p,
        }
    }

    pub fn node(&self) -> Option<usize> {
        match *self {
            Position::Node(n) => Some(n),
            Position::Edge { .. } => None,
        }
    }
}

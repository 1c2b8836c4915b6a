//! The true shortest collision-free path among circles and rectangles: a tangent
//! visibility graph searched by Dijkstra.
//!
//! A shortest path among open convex obstacles is taut: it consists of straight segments
//! that touch obstacles only tangentially, arcs along circles, and bends at rectangle
//! corners. So it lies in the graph whose nodes are start, goal, the rectangle corners and
//! the tangent points on the circles, and whose edges are
//! - segments between start, goal and corners,
//! - the tangent segments from those points to every circle,
//! - the four common tangents of every pair of circles,
//! - the arcs between neighbouring nodes on each circle,
//!
//! each kept only if it enters no obstacle's interior (segments and arcs may touch
//! boundaries). Overlapping obstacles need no special case: the taut path never touches
//! the concave notches where two obstacles cross. The plane is unbounded: the path may
//! leave the control points' box (the spline may too).

use super::obstacle::{Circle, Obstacle};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::{PI, TAU};

/// The shortest collision-free path from start to goal.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortestPath {
    /// Its length, `+inf` if the goal cannot be reached.
    pub length: f64,
    /// The path as a polyline from start to goal (arcs drawn every 2 degrees); empty if
    /// the goal cannot be reached.
    pub points: Vec<[f64; 2]>,
}

#[derive(Debug, Clone, Copy)]
enum Edge {
    Segment,
    /// Along circle `circle` from angle `from`, turning by `sweep` (counter-clockwise > 0).
    Arc {
        circle: usize,
        from: f64,
        sweep: f64,
    },
}

#[derive(Debug, Clone, Copy)]
struct Node {
    p: [f64; 2],
    /// The circle the node lies on, with its angle there.
    on: Option<(usize, f64)>,
}

struct Graph<'a> {
    obstacles: &'a [Obstacle],
    eps: f64,
    nodes: Vec<Node>,
    adj: Vec<Vec<(usize, f64, Edge)>>,
}

fn dir(theta: f64) -> [f64; 2] {
    [theta.cos(), theta.sin()]
}

fn on_circle(c: &Circle, theta: f64) -> [f64; 2] {
    let u = dir(theta);
    [c.centre[0] + c.radius * u[0], c.centre[1] + c.radius * u[1]]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl Graph<'_> {
    fn add_node(&mut self, p: [f64; 2], on: Option<(usize, f64)>) -> usize {
        self.nodes.push(Node { p, on });
        self.adj.push(Vec::new());
        self.nodes.len() - 1
    }

    fn add_edge(&mut self, a: usize, b: usize, len: f64, edge: Edge) {
        let back = match edge {
            Edge::Segment => Edge::Segment,
            Edge::Arc {
                circle,
                from,
                sweep,
            } => Edge::Arc {
                circle,
                from: from + sweep,
                sweep: -sweep,
            },
        };
        self.adj[a].push((b, len, edge));
        self.adj[b].push((a, len, back));
    }

    fn point_free(&self, p: [f64; 2]) -> bool {
        self.obstacles
            .iter()
            .all(|o| o.signed_distance(p) >= -self.eps)
    }

    fn segment_free(&self, a: [f64; 2], b: [f64; 2]) -> bool {
        self.obstacles.iter().all(|o| match o {
            Obstacle::Circle(c) => segment_point_distance(a, b, c.centre) >= c.radius - self.eps,
            Obstacle::Rect(r) => !segment_enters_box(
                a,
                b,
                [r.min[0] + self.eps, r.min[1] + self.eps],
                [r.max[0] - self.eps, r.max[1] - self.eps],
            ),
        })
    }

    /// Adds the segment from node `a` to a new or existing endpoint, if free.
    fn try_segment(&mut self, a: usize, b: End) {
        let pa = self.nodes[a].p;
        let pb = b.point(self);
        if !self.point_free(pb) || !self.segment_free(pa, pb) {
            return;
        }
        let nb = match b {
            End::Node(i) => i,
            End::On(ci, theta) => self.add_node(pb, Some((ci, theta))),
        };
        self.add_edge(a, nb, dist(pa, pb), Edge::Segment);
    }

    /// Adds the common tangent between two circle points, if free.
    fn try_bitangent(&mut self, (i, ti): (usize, f64), (j, tj): (usize, f64)) {
        let (Obstacle::Circle(ci), Obstacle::Circle(cj)) = (self.obstacles[i], self.obstacles[j])
        else {
            return;
        };
        let (pa, pb) = (on_circle(&ci, ti), on_circle(&cj, tj));
        if self.point_free(pa) && self.point_free(pb) && self.segment_free(pa, pb) {
            let a = self.add_node(pa, Some((i, ti)));
            let b = self.add_node(pb, Some((j, tj)));
            self.add_edge(a, b, dist(pa, pb), Edge::Segment);
        }
    }

    /// Connects neighbouring nodes on circle `ci` by the arcs between them that stay free.
    fn add_arcs(&mut self, ci: usize) {
        let Obstacle::Circle(c) = self.obstacles[ci] else {
            return;
        };
        let mut on: Vec<(f64, usize)> = self
            .nodes
            .iter()
            .enumerate()
            .filter_map(|(k, n)| match n.on {
                Some((i, t)) if i == ci => Some((t.rem_euclid(TAU), k)),
                _ => None,
            })
            .collect();
        if on.len() < 2 {
            return;
        }
        on.sort_by(|a, b| a.0.total_cmp(&b.0));
        let crossings = self.crossings(ci);
        for w in 0..on.len() {
            let (ta, a) = on[w];
            let (tb, b) = if w + 1 < on.len() {
                on[w + 1]
            } else {
                (on[0].0 + TAU, on[0].1)
            };
            if self.arc_free(&c, ci, ta, tb, &crossings) {
                let sweep = tb - ta;
                self.add_edge(
                    a,
                    b,
                    c.radius * sweep,
                    Edge::Arc {
                        circle: ci,
                        from: ta,
                        sweep,
                    },
                );
            }
        }
    }

    /// Angles in `[0, 2 pi)` where circle `ci` crosses another obstacle's boundary.
    fn crossings(&self, ci: usize) -> Vec<f64> {
        let Obstacle::Circle(c) = self.obstacles[ci] else {
            return Vec::new();
        };
        let [cx, cy] = c.centre;
        let r = c.radius;
        let mut out = Vec::new();
        for (k, o) in self.obstacles.iter().enumerate() {
            if k == ci {
                continue;
            }
            match o {
                Obstacle::Circle(d) => {
                    let dd = dist(c.centre, d.centre);
                    if dd > 0.0 && dd <= r + d.radius && dd >= (r - d.radius).abs() {
                        let base = (d.centre[1] - cy).atan2(d.centre[0] - cx);
                        let cos = (dd * dd + r * r - d.radius * d.radius) / (2.0 * dd * r);
                        let phi = cos.clamp(-1.0, 1.0).acos();
                        out.extend([base - phi, base + phi]);
                    }
                }
                Obstacle::Rect(q) => {
                    for (axis, value, range) in [
                        (0, q.min[0], [q.min[1], q.max[1]]),
                        (0, q.max[0], [q.min[1], q.max[1]]),
                        (1, q.min[1], [q.min[0], q.max[0]]),
                        (1, q.max[1], [q.min[0], q.max[0]]),
                    ] {
                        let off = value - c.centre[axis];
                        if off.abs() > r {
                            continue;
                        }
                        let h = (r * r - off * off).sqrt();
                        for s in [-h, h] {
                            let along = c.centre[1 - axis] + s;
                            if range[0] <= along && along <= range[1] {
                                let (dx, dy) = if axis == 0 { (off, s) } else { (s, off) };
                                out.push(dy.atan2(dx));
                            }
                        }
                    }
                }
            }
        }
        out.iter_mut().for_each(|t| *t = t.rem_euclid(TAU));
        out
    }

    /// Whether the arc of `c` from `ta` to `tb > ta` enters no other obstacle: between
    /// consecutive crossings the arc is wholly inside or outside, so test one point each.
    fn arc_free(&self, c: &Circle, ci: usize, ta: f64, tb: f64, crossings: &[f64]) -> bool {
        let mut cuts: Vec<f64> = crossings
            .iter()
            .flat_map(|&t| [t, t + TAU])
            .filter(|&t| ta < t && t < tb)
            .collect();
        cuts.sort_by(f64::total_cmp);
        cuts.insert(0, ta);
        cuts.push(tb);
        cuts.windows(2).all(|w| {
            let mid = on_circle(c, (w[0] + w[1]) / 2.0);
            self.obstacles
                .iter()
                .enumerate()
                .all(|(k, o)| k == ci || o.signed_distance(mid) >= -self.eps)
        })
    }
}

/// An endpoint of a candidate segment.
#[derive(Debug, Clone, Copy)]
enum End {
    Node(usize),
    /// A new node on circle `.0` at angle `.1`.
    On(usize, f64),
}

impl End {
    fn point(self, g: &Graph<'_>) -> [f64; 2] {
        match self {
            End::Node(i) => g.nodes[i].p,
            End::On(ci, t) => match g.obstacles[ci] {
                Obstacle::Circle(c) => on_circle(&c, t),
                Obstacle::Rect(_) => [f64::NAN; 2],
            },
        }
    }
}

fn segment_point_distance(a: [f64; 2], b: [f64; 2], p: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist([a[0] + t * dx, a[1] + t * dy], p)
}

/// Whether the segment `a b` meets the open box `(lo, hi)` (Liang-Barsky clipping).
fn segment_enters_box(a: [f64; 2], b: [f64; 2], lo: [f64; 2], hi: [f64; 2]) -> bool {
    if lo[0] >= hi[0] || lo[1] >= hi[1] {
        return false;
    }
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for axis in 0..2 {
        let d = b[axis] - a[axis];
        if d == 0.0 {
            if a[axis] <= lo[axis] || a[axis] >= hi[axis] {
                return false;
            }
            continue;
        }
        let (mut u, mut v) = ((lo[axis] - a[axis]) / d, (hi[axis] - a[axis]) / d);
        if u > v {
            std::mem::swap(&mut u, &mut v);
        }
        t0 = t0.max(u);
        t1 = t1.min(v);
    }
    t0 < t1
}

/// A heap entry ordered by smallest distance first.
#[derive(Debug, PartialEq)]
struct Queued(f64, usize);
impl Eq for Queued {}
impl Ord for Queued {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0)
    }
}
impl PartialOrd for Queued {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The shortest path from `start` to `goal` avoiding the open `obstacles` (already grown
/// by the tool radius). Start and goal must be outside every obstacle (as checked
/// scenarios are).
///
/// Tolerance: a segment or arc may enter an obstacle by at most `1e-9` times the size of
/// the scene (0.1 nm for the paper's box), so that exact tangents are not rejected for
/// rounding.
///
/// ```
/// use optbench_problems::path::{shortest_path, Circle, Obstacle};
/// // No obstacle in the way: the segment.
/// let far = Obstacle::Circle(Circle { centre: [5.0, 5.0], radius: 1.0 });
/// let p = shortest_path([0.0, 0.0], [3.0, 4.0], &[far]);
/// assert!((p.length - 5.0).abs() < 1e-15);
/// ```
pub fn shortest_path(start: [f64; 2], goal: [f64; 2], obstacles: &[Obstacle]) -> ShortestPath {
    let scale = obstacles
        .iter()
        .flat_map(|o| {
            let (lo, hi) = o.bounding_box();
            [lo, hi]
        })
        .chain([start, goal])
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let mut g = Graph {
        obstacles,
        eps: 1e-9 * scale,
        nodes: Vec::new(),
        adj: Vec::new(),
    };
    g.add_node(start, None);
    g.add_node(goal, None);
    for o in obstacles {
        if let Obstacle::Rect(r) = o {
            for p in r.corners() {
                if g.point_free(p) {
                    g.add_node(p, None);
                }
            }
        }
    }
    let points = g.nodes.len();
    for a in 0..points {
        for b in a + 1..points {
            g.try_segment(a, End::Node(b));
        }
    }
    let circles: Vec<(usize, Circle)> = obstacles
        .iter()
        .enumerate()
        .filter_map(|(i, o)| match o {
            Obstacle::Circle(c) => Some((i, *c)),
            Obstacle::Rect(_) => None,
        })
        .collect();
    for a in 0..points {
        let p = g.nodes[a].p;
        for &(ci, c) in &circles {
            let d = dist(p, c.centre);
            let phi = (p[1] - c.centre[1]).atan2(p[0] - c.centre[0]);
            if d <= c.radius + g.eps {
                // On the circle (within tolerance): the point is its own tangent point.
                let on = g.add_node(on_circle(&c, phi), Some((ci, phi)));
                g.add_edge(a, on, 0.0, Edge::Segment);
            } else {
                let alpha = (c.radius / d).acos();
                g.try_segment(a, End::On(ci, phi + alpha));
                g.try_segment(a, End::On(ci, phi - alpha));
            }
        }
    }
    for (x, &(i, ci)) in circles.iter().enumerate() {
        for &(j, cj) in &circles[x + 1..] {
            let d = dist(ci.centre, cj.centre);
            if d == 0.0 {
                continue;
            }
            let base = (cj.centre[1] - ci.centre[1]).atan2(cj.centre[0] - ci.centre[0]);
            if d > (ci.radius - cj.radius).abs() {
                let beta = ((ci.radius - cj.radius) / d).acos();
                for t in [base + beta, base - beta] {
                    g.try_bitangent((i, t), (j, t));
                }
            }
            if d > ci.radius + cj.radius {
                let beta = ((ci.radius + cj.radius) / d).acos();
                for t in [base + beta, base - beta] {
                    g.try_bitangent((i, t), (j, t + PI));
                }
            }
        }
    }
    for &(ci, _) in &circles {
        g.add_arcs(ci);
    }
    dijkstra(&g)
}

fn dijkstra(g: &Graph<'_>) -> ShortestPath {
    let n = g.nodes.len();
    let mut best = vec![f64::INFINITY; n];
    let mut prev: Vec<Option<(usize, Edge)>> = vec![None; n];
    let mut heap = BinaryHeap::new();
    best[0] = 0.0;
    heap.push(Queued(0.0, 0));
    while let Some(Queued(d, u)) = heap.pop() {
        if d > best[u] {
            continue;
        }
        if u == 1 {
            break;
        }
        for &(v, len, edge) in &g.adj[u] {
            let nd = d + len;
            if nd < best[v] {
                best[v] = nd;
                prev[v] = Some((u, edge));
                heap.push(Queued(nd, v));
            }
        }
    }
    if !best[1].is_finite() {
        return ShortestPath {
            length: f64::INFINITY,
            points: Vec::new(),
        };
    }
    // Walk back from the goal, then draw forwards.
    let mut hops = Vec::new();
    let mut at = 1;
    while let Some((u, edge)) = prev[at] {
        hops.push((u, at, edge));
        at = u;
    }
    let mut points = vec![g.nodes[0].p];
    for &(_, v, edge) in hops.iter().rev() {
        if let Edge::Arc {
            circle,
            from,
            sweep,
        } = edge
            && let Obstacle::Circle(c) = g.obstacles[circle]
        {
            let steps = (sweep.abs() / (PI / 90.0)).ceil().max(1.0) as usize;
            for s in 1..steps {
                points.push(on_circle(&c, from + sweep * s as f64 / steps as f64));
            }
        }
        points.push(g.nodes[v].p);
    }
    ShortestPath {
        length: best[1],
        points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_clipping_touching_is_not_entering() {
        let (lo, hi) = ([0.0, 0.0], [1.0, 1.0]);
        assert!(segment_enters_box([-1.0, 0.5], [2.0, 0.5], lo, hi));
        assert!(
            !segment_enters_box([-1.0, 1.0], [2.0, 1.0], lo, hi),
            "along an edge"
        );
        assert!(
            !segment_enters_box([0.0, 2.0], [2.0, 0.0], lo, hi),
            "through a corner"
        );
        assert!(!segment_enters_box([2.0, 2.0], [3.0, 0.5], lo, hi));
    }

    #[test]
    fn the_path_polyline_has_the_reported_length_up_to_arc_chords() {
        let c = Obstacle::Circle(Circle {
            centre: [0.0, 0.0],
            radius: 1.0,
        });
        let p = shortest_path([-3.0, 0.0], [3.0, 0.0], &[c]);
        let poly: f64 = p.points.windows(2).map(|w| dist(w[0], w[1])).sum();
        assert_eq!(p.points.first(), Some(&[-3.0, 0.0]));
        assert_eq!(p.points.last(), Some(&[3.0, 0.0]));
        // Chords of 2-degree steps are shorter than arcs by a relative 5e-5 at most.
        assert!(poly <= p.length + 1e-12 && poly > p.length * (1.0 - 1e-4));
    }

    #[test]
    fn an_enclosed_goal_is_unreachable() {
        // The goal at the origin is ringed by four overlapping rectangles.
        let r = |min: [f64; 2], max: [f64; 2]| Obstacle::Rect(super::super::Rect { min, max });
        let ring = [
            r([-2.0, 1.0], [2.0, 2.0]),
            r([-2.0, -2.0], [2.0, -1.0]),
            r([-2.0, -2.0], [-1.0, 2.0]),
            r([1.0, -2.0], [2.0, 2.0]),
        ];
        let p = shortest_path([5.0, 5.0], [0.0, 0.0], &ring);
        assert!(p.length.is_infinite() && p.points.is_empty());
    }
}

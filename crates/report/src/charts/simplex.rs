//! The probability simplex of a Bayesian comparison, as baycomp draws it: a triangle
//! whose vertices are "left better" (bottom left), "equivalent" (top) and "right better"
//! (bottom right), each Monte Carlo sample a dot at its barycentric coordinates, and
//! the three regions where one probability is the largest separated by lines from the
//! centre to the edges' midpoints.

use super::{ChartError, ChartResult, FONT, colour, svg};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Pixel size of the chart.
const SIZE: (u32, u32) = (520, 480);

/// The simplex plot of `points` (`[left, rope, right]`, each summing to 1).
pub(crate) fn simplex(title: &str, labels: &[String; 3], points: &[[f64; 3]]) -> ChartResult {
    if points.is_empty() {
        return Err(ChartError::NoData("no sample to draw".into()));
    }
    let (l, t, r) = (
        (60.0, 410.0),
        (260.0, 410.0 - 200.0 * 3f64.sqrt()),
        (460.0, 410.0),
    );
    let at = |p: [f64; 3]| -> (i32, i32) {
        let x = p[0] * l.0 + p[1] * t.0 + p[2] * r.0;
        let y = p[0] * l.1 + p[1] * t.1 + p[2] * r.1;
        (x.round() as i32, y.round() as i32)
    };
    let corner = |c: (f64, f64)| (c.0.round() as i32, c.1.round() as i32);
    let grey = ShapeStyle::from(&RGBColor(150, 150, 150)).stroke_width(1);
    let black = ShapeStyle::from(&BLACK).stroke_width(1);
    let font = |size: u32| TextStyle::from((FONT, size).into_font());
    svg(SIZE, |root| {
        root.draw(&Text::new(
            title.to_owned(),
            (260, 8),
            font(15).pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(super::err)?;
        let third = [1.0 / 3.0; 3];
        for mid in [[0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5]] {
            root.draw(&PathElement::new(vec![at(third), at(mid)], grey))
                .map_err(super::err)?;
        }
        let dot = colour(0).mix(0.35).filled();
        for p in points {
            root.draw(&Circle::new(at(*p), 2, dot))
                .map_err(super::err)?;
        }
        root.draw(&PathElement::new(
            vec![corner(l), corner(t), corner(r), corner(l)],
            black,
        ))
        .map_err(super::err)?;
        let anchors = [
            (corner(l), (0, 14), Pos::new(HPos::Center, VPos::Top)),
            (corner(t), (0, -8), Pos::new(HPos::Center, VPos::Bottom)),
            (corner(r), (0, 14), Pos::new(HPos::Center, VPos::Top)),
        ];
        for (label, ((x, y), (dx, dy), pos)) in labels.iter().zip(anchors) {
            root.draw(&Text::new(
                label.clone(),
                (x + dx, y + dy),
                font(13).pos(pos),
            ))
            .map_err(super::err)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_one_dot_per_sample() {
        let labels = ["a".to_owned(), "rope".to_owned(), "b".to_owned()];
        let svg = simplex("t", &labels, &[[1.0, 0.0, 0.0], [0.2, 0.3, 0.5]]).unwrap();
        assert_eq!(svg.matches("<circle").count(), 2);
        assert!(simplex("t", &labels, &[]).is_err());
    }
}

//! The `rgb_array` picture of a walk: lateral bounds, footfalls, the path of the centre of mass,
//! the body and both legs, drawn with `tiny-skia` from the engine's own samples (so the picture
//! shows exactly what the engine computed). World `+y` (the heading) points up the image.

use benthic_model::engine::{Leg, Walker};
use benthic_model::vec2::Vec2;
use tiny_skia::{
    Color, FillRule, LineCap, Paint, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform,
};

/// Background (sand).
pub const BACKGROUND: [u8; 3] = [246, 241, 228];
/// Left footfalls and leg.
pub const LEFT: [u8; 3] = [31, 119, 180];
/// Right footfalls and leg.
pub const RIGHT: [u8; 3] = [230, 120, 20];
/// The body.
pub const BODY: [u8; 3] = [110, 96, 84];
/// The lateral bounds.
pub const BOUND: [u8; 3] = [200, 40, 40];
/// Leg lengths visible across the image.
const VIEW_WIDTH: f64 = 8.0;
/// Height of the body in the image, as a fraction from the top: more trail behind than ahead.
const BODY_AT: f64 = 0.25;

fn paint(rgb: [u8; 3], alpha: u8) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(rgb[0], rgb[1], rgb[2], alpha);
    p.anti_alias = true;
    p
}

fn stroke(width: f32) -> Stroke {
    Stroke {
        width,
        line_cap: LineCap::Round,
        ..Stroke::default()
    }
}

/// World to pixel coordinates.
struct View {
    centre: Vec2,
    scale: f64,
    width: f64,
    height: f64,
}

impl View {
    fn px(&self, p: Vec2) -> (f32, f32) {
        let x = self.width / 2.0 + (p.x - self.centre.x) * self.scale;
        let y = self.height * BODY_AT - (p.y - self.centre.y) * self.scale;
        (x as f32, y as f32)
    }
}

/// Draws `walker` into a `height x width` RGB image (row-major, 3 bytes a pixel). `lateral_bound`
/// draws the environment's bounds at `x = +-bound` and centres the view laterally on `x = 0`.
pub fn draw(walker: &Walker, lateral_bound: Option<f64>, width: u32, height: u32) -> Vec<u8> {
    let mut pm = Pixmap::new(width, height).expect("size checked by the caller");
    pm.fill(Color::from_rgba8(
        BACKGROUND[0],
        BACKGROUND[1],
        BACKGROUND[2],
        255,
    ));
    let len = walker.body.leg_length;
    let samples = walker.sample(8);
    let now = walker.state;
    let view = View {
        centre: Vec2::new(
            if lateral_bound.is_some() {
                0.0
            } else {
                now.position.x
            },
            now.position.y,
        ),
        scale: width as f64 / (VIEW_WIDTH * len),
        width: width as f64,
        height: height as f64,
    };
    let id = Transform::identity();
    let unit = (width.min(height) as f32 / 400.0).max(0.5);

    // Grid: one line per leg length, forward, so that progress is visible.
    let grid = paint([225, 218, 200], 255);
    let rows = (height as f64 / view.scale).ceil() as i64 + 2;
    let y0 = (now.position.y / len).floor() as i64;
    for k in (y0 - rows)..=(y0 + rows) {
        let (_, y) = view.px(Vec2::new(0.0, k as f64 * len));
        if (-2.0..=height as f32 + 2.0).contains(&y) {
            let mut pb = PathBuilder::new();
            pb.move_to(0.0, y);
            pb.line_to(width as f32, y);
            if let Some(p) = pb.finish() {
                pm.stroke_path(&p, &grid, &stroke(unit), id, None);
            }
        }
    }
    if let Some(b) = lateral_bound {
        let mut s = stroke(1.5 * unit);
        s.dash = StrokeDash::new(vec![8.0 * unit, 6.0 * unit], 0.0);
        for side in [-1.0, 1.0] {
            let (x, _) = view.px(Vec2::new(side * b, 0.0));
            let mut pb = PathBuilder::new();
            pb.move_to(x, 0.0);
            pb.line_to(x, height as f32);
            if let Some(p) = pb.finish() {
                pm.stroke_path(&p, &paint(BOUND, 200), &s, id, None);
            }
        }
    }
    // Path of the centre of mass.
    if samples.len() > 1 {
        let mut pb = PathBuilder::new();
        let (x, y) = view.px(Vec2::new(samples[0].x, samples[0].y));
        pb.move_to(x, y);
        for s in &samples[1..] {
            let (x, y) = view.px(Vec2::new(s.x, s.y));
            pb.line_to(x, y);
        }
        if let Some(p) = pb.finish() {
            pm.stroke_path(&p, &paint([90, 90, 90], 200), &stroke(1.5 * unit), id, None);
        }
    }
    // Footfalls.
    let r_foot = (0.06 * len * view.scale) as f32;
    for st in &walker.stances {
        let (x, y) = view.px(st.foot);
        let c = if st.command.leg == Leg::Left {
            LEFT
        } else {
            RIGHT
        };
        if let Some(p) = PathBuilder::from_circle(x, y, r_foot.max(1.5)) {
            pm.fill_path(&p, &paint(c, 255), FillRule::Winding, id, None);
        }
    }
    // Legs: the stance leg to its foot, the swing leg at its drawn angle.
    let (alpha_left, alpha_right, stance_leg) = match samples.last() {
        Some(s) => (s.alpha_left, s.alpha_right, Some(s.stance_leg)),
        None => (
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
            None,
        ),
    };
    let centre = view.px(now.position);
    for (leg, alpha, colour) in [
        (Leg::Left, alpha_left, LEFT),
        (Leg::Right, alpha_right, RIGHT),
    ] {
        if !alpha.is_finite() {
            continue;
        }
        let on_ground = stance_leg == Some(leg);
        // The stance leg ends at its foot exactly; the swing leg's angle is only drawn.
        let foot = match walker.stances.last() {
            Some(st) if on_ground => st.foot,
            _ => {
                let local = Vec2::new(leg.sign() * alpha.sin(), -alpha.cos()) * len;
                now.position + local.rotated(now.heading)
            }
        };
        let (fx, fy) = view.px(foot);
        let mut pb = PathBuilder::new();
        pb.move_to(centre.0, centre.1);
        pb.line_to(fx, fy);
        if let Some(p) = pb.finish() {
            let w = if on_ground { 4.0 } else { 2.5 } * unit;
            pm.stroke_path(
                &p,
                &paint(colour, if on_ground { 255 } else { 170 }),
                &stroke(w),
                id,
                None,
            );
        }
        if on_ground {
            if let Some(p) = PathBuilder::from_circle(fx, fy, 1.6 * r_foot.max(1.5)) {
                pm.stroke_path(&p, &paint(colour, 255), &stroke(2.0 * unit), id, None);
            }
        }
    }
    // Body: a disc elongated along the heading, with a mark at the front.
    let (bw, bl) = (0.5 * len * view.scale, 0.7 * len * view.scale);
    if let Some(rect) = Rect::from_xywh(
        centre.0 - (bw / 2.0) as f32,
        centre.1 - (bl / 2.0) as f32,
        bw as f32,
        bl as f32,
    ) {
        if let Some(p) = PathBuilder::from_oval(rect) {
            // Screen y points down, so a counter-clockwise world turn is clockwise on screen.
            let t = Transform::from_rotate_at(-now.heading.to_degrees() as f32, centre.0, centre.1);
            pm.fill_path(&p, &paint(BODY, 255), FillRule::Winding, t, None);
            pm.stroke_path(&p, &paint([50, 42, 36], 255), &stroke(1.5 * unit), t, None);
        }
    }
    let front = now.position + Vec2::new(0.0, 0.25 * len).rotated(now.heading);
    let (hx, hy) = view.px(front);
    if let Some(p) = PathBuilder::from_circle(hx, hy, (0.06 * len * view.scale) as f32) {
        pm.fill_path(
            &p,
            &paint([250, 250, 240], 255),
            FillRule::Winding,
            id,
            None,
        );
    }
    // The background is opaque, so premultiplied RGBA is plain RGBA: drop alpha.
    pm.data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use benthic_model::engine::{alternating_commands, Body, BodyState};

    fn pixel(img: &[u8], w: u32, x: u32, y: u32) -> [u8; 3] {
        let i = 3 * (y * w + x) as usize;
        [img[i], img[i + 1], img[i + 2]]
    }

    fn count(img: &[u8], rgb: [u8; 3], tol: i32) -> usize {
        img.chunks_exact(3)
            .filter(|p| (0..3).all(|k| (p[k] as i32 - rgb[k] as i32).abs() <= tol))
            .count()
    }

    #[test]
    fn body_at_its_place_and_footfalls_in_both_colours() {
        let body = Body::unit(1.0).unwrap();
        let mut w = Walker::new(body, BodyState::at_rest());
        w.run(&alternating_commands(Leg::Right, 0.4, 1.0, 2.25, 6))
            .unwrap();
        let (width, height) = (300, 200);
        let img = draw(&w, Some(1.0), width, height);
        assert_eq!(img.len(), (3 * width * height) as usize);
        // The view is centred laterally on x = 0 (the bounds), so the body is drawn at its own x
        // from the middle, at BODY_AT of the height; sample just off its centre (the centre holds
        // the legs' joint) along the heading, between the joint and the front mark.
        let scale = width as f64 / VIEW_WIDTH;
        let cx = (width as f64 / 2.0 + w.state.position.x * scale).round() as u32;
        let cy = (height as f64 * BODY_AT - 0.12 * scale).round() as u32;
        let p = pixel(&img, width, cx, cy);
        assert!(
            (0..3).all(|k| (p[k] as i32 - BODY[k] as i32).abs() < 40),
            "{p:?}"
        );
        assert!(count(&img, LEFT, 12) > 10, "left footfalls");
        assert!(count(&img, RIGHT, 12) > 10, "right footfalls");
        // Background dominates; a corner is background.
        assert_eq!(pixel(&img, width, 1, 1), BACKGROUND);
    }

    #[test]
    fn a_fresh_walker_draws_a_body_and_no_footfalls() {
        let w = Walker::new(Body::unit(1.0).unwrap(), BodyState::at_rest());
        let img = draw(&w, None, 200, 150);
        assert_eq!(img.len(), 200 * 150 * 3);
        assert!(count(&img, BODY, 20) > 20);
        // No footfall discs; the legs are drawn, but thin: far fewer leg-coloured pixels than body.
        assert!(count(&img, LEFT, 8) < count(&img, BODY, 20));
    }
}

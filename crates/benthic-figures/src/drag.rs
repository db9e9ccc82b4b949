//! Fig. S2: bifurcation diagrams under drag, one panel per drag value.

use crate::bifurcation::DiagramFigure;
use crate::{Figure, Result};
use benthic_tasks::drag::DragResult;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Fig. S2 panels side by side.
pub struct PanelFigure {
    /// The panels.
    pub panels: Vec<DiagramFigure>,
    /// Columns of the layout.
    pub cols: usize,
}

impl Figure for PanelFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let rows = self.panels.len().div_ceil(self.cols);
        let areas = root.split_evenly((rows, self.cols));
        for (p, area) in self.panels.iter().zip(areas.iter()) {
            p.draw(area)?;
        }
        Ok(())
    }
}

impl PanelFigure {
    /// The panels of Fig. S2, titled with Cd, kappa and the swept-angle model.
    pub fn of(r: &DragResult) -> Self {
        let panels = r
            .cases
            .iter()
            .map(|c| {
                let mut fig = DiagramFigure::new(&c.diagram, r.v_max);
                fig.x_range = (0.0, r.gamma_max);
                // A second, unstable period-1 family enters the searched speeds from above at
                // large gamma (cut at v_max): a fragment with no bearing on the drag's effect.
                fig.curves
                    .retain(|(_, pts)| pts.iter().any(|p| p.1 < 0.9 * r.v_max));
                fig.title = format!(
                    "Cd = {}, κ = {}, {} sweep",
                    crate::style::num(c.cd, 3),
                    crate::style::num(c.kappa, 4),
                    r.sweep
                );
                fig
            })
            .collect::<Vec<_>>();
        let cols = if panels.len() <= 1 {
            1
        } else if panels.len() <= 4 {
            2
        } else {
            3
        };
        PanelFigure { panels, cols }
    }

    /// Its size: 620 x 460 pixels a panel.
    pub fn pixels(&self) -> (u32, u32) {
        let rows = self.panels.len().div_ceil(self.cols);
        (620 * self.cols as u32, 460 * rows as u32)
    }
}

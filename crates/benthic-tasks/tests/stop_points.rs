//! The stop points of the tasks other than learning: with a stop requested (`benthic_interrupt`:
//! a signal, Python's Ctrl-C) each returns its interruption, naming itself, instead of a grid
//! whose cells it never computed; without one it returns the full result. One test in its own
//! binary: the request is process-wide.

use benthic_tasks::{basins, drag, orbit_diagram, two_param, TaskError};

fn stopped<T>(r: benthic_tasks::Result<T>) -> String {
    match r {
        Err(e @ TaskError::Interrupted(_)) => {
            assert!(e.is_interrupted());
            e.to_string()
        }
        Err(e) => panic!("not an interruption: {e}"),
        Ok(_) => panic!("ran to the end with a stop requested"),
    }
}

#[test]
fn every_grid_task_stops_on_request_and_runs_without_one() {
    let basins = basins::BasinsSettings {
        grid: [8, 8],
        ..Default::default()
    };
    let two_param = two_param::TwoParamSettings {
        grid: [6, 5],
        ..Default::default()
    };
    let orbit = orbit_diagram::OrbitDiagramSettings {
        columns: 10,
        ..Default::default()
    };
    let drag = drag::DragSettings::default();

    benthic_interrupt::request_stop();
    let messages = [
        stopped(basins::run(&basins)),
        stopped(two_param::run(&two_param)),
        stopped(orbit_diagram::run(&orbit)),
        stopped(drag::run(&drag)),
    ];
    benthic_interrupt::clear();
    for (m, task) in messages
        .iter()
        .zip(["basins", "regime map", "orbit diagram", "drag diagrams"])
    {
        assert_eq!(
            m,
            &format!("stopped on request during the {task}; nothing of it is kept, run it again")
        );
    }

    // Without a request the cells are computed (a blank cell is aperiodic with 0 steps, has no
    // fixed point and period 0, or is an empty column).
    let b = basins::run(&basins).unwrap();
    assert_eq!(b.cells.len(), 64);
    assert!(b.cells.iter().any(|c| c.steps > 0));
    let t = two_param::run(&two_param).unwrap();
    assert_eq!(t.cells.len(), 30);
    assert!(t.cells.iter().any(|c| c.fixed_points > 0));
    let o = orbit_diagram::run(&orbit).unwrap();
    assert!(o.columns.iter().all(|c| !c.attractor.points.is_empty()));
    assert!(drag::run(&drag).unwrap().cases.len() >= 2);
}

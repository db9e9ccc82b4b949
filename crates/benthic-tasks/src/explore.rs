//! The browser explorer (docs/explore.md) served on localhost: the page's static files (`web/` and
//! the WebAssembly module built into `web/pkg/` by `scripts/build-web`), built first if missing.
//!
//! The CLI's `benthic explore` serves until Ctrl-C ([`Explorer::serve`]); Python's
//! `benthic.explore()` serves from a background thread and stops on request ([`Explorer::stop`]).
//! All the explorer's computing happens in the page, by `benthic-web` over these tasks.
//!
//! ```no_run
//! use benthic_tasks::explore::{self, Build, ExploreSettings};
//! let settings = ExploreSettings { port: 0, build: Build::Never, ..ExploreSettings::default() };
//! let explorer = explore::start(&settings, &|_| {}).unwrap();
//! println!("{}", explorer.url()); // http://127.0.0.1:<a free port>/
//! explorer.serve(); // until explorer.stop() from another thread
//! ```

use crate::{input, Result, TaskError};
use serde::{Deserialize, Serialize};
use std::path::{Component, Path, PathBuf};

/// The built module, relative to the page's directory.
pub const MODULE: &str = "pkg/benthic_web_bg.wasm";

/// The source tree this library was built from: its `web/` is the default page and its
/// `scripts/build-web` builds the module.
fn source_tree() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// When to build the WebAssembly module before serving.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Build {
    /// Build it only if it is missing (the first run; a few minutes).
    #[default]
    IfMissing,
    /// Rebuild it even if it is there.
    Always,
    /// Never build: refuse if it is missing.
    Never,
}

/// What to serve and where.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ExploreSettings {
    /// The page's directory; `None` is `web/` of this source tree.
    pub dir: Option<PathBuf>,
    /// Port on 127.0.0.1 (0: any free port).
    pub port: u16,
    /// When to build the module.
    pub build: Build,
}

impl Default for ExploreSettings {
    fn default() -> Self {
        ExploreSettings {
            dir: None,
            port: 8000,
            build: Build::IfMissing,
        }
    }
}

impl ExploreSettings {
    /// The page's directory, refused unless it holds an `index.html`.
    pub fn page_dir(&self) -> Result<PathBuf> {
        let dir = self
            .dir
            .clone()
            .unwrap_or_else(|| source_tree().join("web"));
        if !dir.join("index.html").is_file() {
            return Err(input(format!(
                "invalid dir {}: no index.html there (expected the explorer's web/ directory)",
                dir.display()
            )));
        }
        Ok(dir)
    }
}

/// The explorer being served: its address, and the loop that answers requests.
pub struct Explorer {
    server: tiny_http::Server,
    dir: PathBuf,
    port: u16,
}

impl std::fmt::Debug for Explorer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Explorer")
            .field("dir", &self.dir)
            .field("port", &self.port)
            .finish()
    }
}

/// Builds the module if `settings.build` asks for it (calling `on_build` with the script first,
/// so that a front end can say why the first run takes minutes), then listens on
/// 127.0.0.1:`port`. Requests are answered by [`Explorer::serve`].
pub fn start(settings: &ExploreSettings, on_build: &dyn Fn(&Path)) -> Result<Explorer> {
    let dir = settings.page_dir()?;
    let missing = !dir.join(MODULE).is_file();
    if settings.build == Build::Always || missing {
        let script = source_tree().join("scripts/build-web");
        if settings.build == Build::Never || !script.is_file() {
            return Err(input(format!(
                "the explorer is not built ({} is missing): run scripts/build-web from the source tree",
                dir.join(MODULE).display()
            )));
        }
        on_build(&script);
        let status = std::process::Command::new(&script)
            .status()
            .map_err(|e| TaskError::Failed(format!("cannot run {}: {e}", script.display())))?;
        if !status.success() {
            return Err(TaskError::Failed(format!(
                "{} failed ({status})",
                script.display()
            )));
        }
    }
    let server = tiny_http::Server::http(("127.0.0.1", settings.port))
        .map_err(|e| input(format!("cannot listen on 127.0.0.1:{}: {e}", settings.port)))?;
    let port = server
        .server_addr()
        .to_ip()
        .map_or(settings.port, |addr| addr.port());
    Ok(Explorer { server, dir, port })
}

impl Explorer {
    /// The port it listens on (the one the system chose for port 0).
    pub fn port(&self) -> u16 {
        self.port
    }

    /// The page's address.
    pub fn url(&self) -> String {
        format!("http://127.0.0.1:{}/", self.port)
    }

    /// The directory served.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Answers requests until [`Explorer::stop`]: files under the page's directory, 404 for
    /// anything else (nothing outside it is ever read).
    pub fn serve(&self) {
        for request in self.server.incoming_requests() {
            let file = resolve(&self.dir, request.url());
            let response = match file.as_deref().map(|f| (f, std::fs::read(f))) {
                Some((f, Ok(bytes))) => {
                    let header = tiny_http::Header::from_bytes("Content-Type", content_type(f))
                        .expect("the content types are ASCII");
                    tiny_http::Response::from_data(bytes).with_header(header)
                }
                _ => tiny_http::Response::from_data(b"not found".to_vec()).with_status_code(404),
            };
            // A client that went away is no error of the server's.
            let _ = request.respond(response);
        }
    }

    /// Makes [`Explorer::serve`] return (from another thread).
    pub fn stop(&self) {
        self.server.unblock();
    }
}

fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        _ => "application/octet-stream",
    }
}

/// The file a request path names under `root`, or None for anything that leaves it: a `..`, or
/// a symbolic link that points out of `root` (only files whose real path is inside are served).
fn resolve(root: &Path, url: &str) -> Option<PathBuf> {
    let path = url.split(['?', '#']).next().unwrap_or("/");
    let rel = Path::new(path.trim_start_matches('/'));
    if rel.components().any(|c| !matches!(c, Component::Normal(_))) {
        return None;
    }
    let file = root.join(rel);
    let file = if file.is_dir() {
        file.join("index.html")
    } else {
        file
    };
    let real = file.canonicalize().ok()?;
    real.starts_with(root.canonicalize().ok()?).then_some(real)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::{Read, Write};

    #[test]
    fn requests_stay_inside_the_page_directory() {
        let root = source_tree().join("web");
        let real = root.canonicalize().unwrap();
        assert_eq!(
            resolve(&root, "/?alpha0=2.25").unwrap(),
            real.join("index.html")
        );
        assert_eq!(resolve(&root, "/app.js#x").unwrap(), real.join("app.js"));
        for bad in [
            "/../Cargo.toml",
            "/pkg/../../x",
            "/./app.js",
            "/no-such-file",
        ] {
            assert!(resolve(&root, bad).is_none(), "{bad}");
        }
        // A symbolic link out of the served folder is not followed; one inside it is.
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("index.html"), "page").unwrap();
        let outside = tempfile::tempdir().unwrap();
        std::fs::write(outside.path().join("secret"), "key").unwrap();
        std::os::unix::fs::symlink(outside.path().join("secret"), dir.path().join("leak")).unwrap();
        std::os::unix::fs::symlink(dir.path().join("index.html"), dir.path().join("alias"))
            .unwrap();
        assert!(resolve(dir.path(), "/leak").is_none());
        assert!(resolve(dir.path(), "/alias").is_some());
        assert_eq!(content_type(Path::new("a.wasm")), "application/wasm");
    }

    /// One HTTP/1.0 GET, the whole response as text.
    fn get(port: u16, path: &str) -> String {
        let mut s = std::net::TcpStream::connect(("127.0.0.1", port)).unwrap();
        write!(s, "GET {path} HTTP/1.0\r\nHost: localhost\r\n\r\n").unwrap();
        let mut text = String::new();
        s.read_to_string(&mut text).unwrap();
        text
    }

    #[test]
    fn a_started_explorer_serves_its_page_and_stops_on_request() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("index.html"), "<p>page</p>").unwrap();
        std::fs::create_dir(dir.path().join("pkg")).unwrap();
        std::fs::write(dir.path().join(MODULE), b"\0asm").unwrap();
        let settings = ExploreSettings {
            dir: Some(dir.path().into()),
            port: 0,
            build: Build::Never,
        };
        let explorer =
            std::sync::Arc::new(start(&settings, &|_| panic!("nothing to build")).unwrap());
        assert_ne!(explorer.port(), 0);
        assert_eq!(
            explorer.url(),
            format!("http://127.0.0.1:{}/", explorer.port())
        );
        let serving = {
            let e = explorer.clone();
            std::thread::spawn(move || e.serve())
        };
        let page = get(explorer.port(), "/?alpha0=2.25");
        assert!(
            page.starts_with("HTTP/1.0 200") || page.starts_with("HTTP/1.1 200"),
            "{page}"
        );
        assert!(
            page.contains("text/html") && page.ends_with("<p>page</p>"),
            "{page}"
        );
        let module = get(explorer.port(), "/pkg/benthic_web_bg.wasm");
        assert!(module.contains("application/wasm"), "{module}");
        assert!(get(explorer.port(), "/../secret").contains(" 404 "));
        explorer.stop();
        serving.join().unwrap();
    }

    #[test]
    fn a_page_that_is_missing_or_not_built_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let err = ExploreSettings {
            dir: Some(dir.path().into()),
            ..ExploreSettings::default()
        }
        .page_dir()
        .unwrap_err();
        assert!(err.to_string().contains("no index.html there"), "{err}");
        std::fs::write(dir.path().join("index.html"), "page").unwrap();
        let err = start(
            &ExploreSettings {
                dir: Some(dir.path().into()),
                port: 0,
                build: Build::Never,
            },
            &|_| panic!("never builds"),
        )
        .unwrap_err();
        assert!(
            err.to_string().contains("the explorer is not built"),
            "{err}"
        );
        assert!(err.is_input());
    }
}

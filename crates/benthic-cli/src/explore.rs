//! `benthic explore`: builds the browser explorer if it is missing (scripts/build-web), serves
//! its static files on localhost and prints the URL (docs/explore.md).

use crate::cmd::input_error;
use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Component, Path, PathBuf};

/// Serves the interactive explorer (Fig. 3, cobweb, walker, basins, regime map, policies).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  benthic explore\n  benthic explore --port 8080\n\nOpen the printed URL; add ?alpha0=2.25&gamma=0.1&kappa=0 to start from a view. The page is static files (web/ and the built web/pkg/): any web server can host them."
)]
pub struct Args {
    /// Port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 8000)]
    pub port: u16,
    /// The page's directory (default: web/ of this source tree).
    #[arg(long)]
    pub dir: Option<PathBuf>,
    /// Rebuild the WebAssembly module even if it is there.
    #[arg(long)]
    pub rebuild: bool,
    /// Never build: fail if the module is missing.
    #[arg(long, conflicts_with = "rebuild")]
    pub no_build: bool,
}

/// The built module, relative to the page's directory.
const MODULE: &str = "pkg/benthic_web_bg.wasm";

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

/// `benthic explore`.
pub fn run(a: &Args) -> Result<()> {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = a.dir.clone().unwrap_or_else(|| source.join("web"));
    if !dir.join("index.html").is_file() {
        return Err(input_error(format!(
            "invalid dir {}: no index.html there (expected the explorer's web/ directory)",
            dir.display()
        )));
    }
    if a.rebuild || !dir.join(MODULE).is_file() {
        let script = source.join("scripts/build-web");
        if a.no_build || !script.is_file() {
            return Err(input_error(format!(
                "the explorer is not built ({} is missing): run scripts/build-web from the source tree",
                dir.join(MODULE).display()
            )));
        }
        crate::errln!("building the explorer: {}", script.display());
        let status = std::process::Command::new(&script)
            .status()
            .with_context(|| format!("cannot run {}", script.display()))?;
        anyhow::ensure!(status.success(), "{} failed ({status})", script.display());
    }
    let server = tiny_http::Server::http(("127.0.0.1", a.port))
        .map_err(|e| input_error(format!("cannot listen on 127.0.0.1:{}: {e}", a.port)))?;
    let port = server
        .server_addr()
        .to_ip()
        .map_or(a.port, |addr| addr.port());
    let mut out = std::io::stdout();
    writeln!(
        out,
        "benthic explorer: http://127.0.0.1:{port}/ (Ctrl-C stops)"
    )?;
    out.flush()?;
    for request in server.incoming_requests() {
        let file = resolve(&dir, request.url());
        let response = match file.as_deref().map(|f| (f, std::fs::read(f))) {
            Some((f, Ok(bytes))) => {
                let header =
                    tiny_http::Header::from_bytes("Content-Type", content_type(f)).expect("ascii");
                tiny_http::Response::from_data(bytes).with_header(header)
            }
            _ => tiny_http::Response::from_data(b"not found".to_vec()).with_status_code(404),
        };
        // A client that went away is no error of the server's.
        let _ = request.respond(response);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_stay_inside_the_page_directory() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web");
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
}

//! The resource location fmi2Instantiate receives, as a directory path.

use std::path::PathBuf;

/// The directory of a resource-location URI: file:///abs, file:/abs, file://host/abs,
/// percent-encoded; a plain path is taken as is.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(r) = uri.strip_prefix("file://") {
        // file:///abs or file://localhost/abs
        match r.find('/') {
            Some(0) => r,
            Some(i) if &r[..i] == "localhost" => &r[i..],
            _ => {
                return Err(format!(
                    "resource location {uri}: only local file URIs are supported"
                ));
            }
        }
    } else if let Some(r) = uri.strip_prefix("file:") {
        r
    } else if uri.contains("://") {
        return Err(format!(
            "resource location {uri}: only file URIs are supported"
        ));
    } else {
        uri
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = rest
                .get(i + 1..i + 3)
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location {uri}: bad percent-encoding"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let path = String::from_utf8(out).map_err(|_| format!("resource location {uri}: not UTF-8"))?;
    Ok(PathBuf::from(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris() {
        assert_eq!(
            resource_path("file:///tmp/a%20b/resources").unwrap(),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(
            resource_path("file:/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(
            resource_path("file://localhost/tmp/x/").unwrap(),
            PathBuf::from("/tmp/x/")
        );
        assert!(resource_path("http://example.com/x").is_err());
        assert!(resource_path("file:///tmp/%zz").is_err());
    }
}

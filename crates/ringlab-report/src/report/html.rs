//! Small HTML helpers: escaping, number formatting, base64 for data URIs, the style sheet.

/// Escape text for HTML element content and attribute values.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A number for people: integers as they are, others with 6 significant digits,
/// scientific notation outside 1e-4 … 1e9.
pub fn fmt_number(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞".into() } else { "−∞".into() };
    }
    if v == v.trunc() && v.abs() < 1e15 {
        return format!("{}", v as i64);
    }
    let r = ringlab_common::units::round_sig(v, 6);
    let a = r.abs();
    if !(1e-4..1e9).contains(&a) {
        let s = format!("{r:.5e}");
        // trim trailing zeros of the mantissa: 1.50000e-7 → 1.5e-7
        if let Some((m, e)) = s.split_once('e') {
            let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
            return format!("{m}e{e}");
        }
        return s;
    }
    format!("{r}")
}

/// An anchor id from a path or title: lower-case letters, digits and dashes.
pub fn anchor(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('-') {
            out.push('-');
        }
    }
    out.trim_matches('-').to_string()
}

/// Standard base64 (RFC 4648) for data URIs.
pub fn base64(bytes: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(T[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// The style sheet, inline: the report must read offline, without any fetched resource.
pub const CSS: &str = r#"
:root { --fg: #1d1d1f; --muted: #5f6368; --line: #dadce0; --bg-alt: #f6f8fa; --accent: #0072b2; --warn-bg: #fff4e5; --warn-line: #e69f00; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--fg); background: #fff; font: 15px/1.5 system-ui, -apple-system, "Segoe UI", "DejaVu Sans", Roboto, sans-serif; }
header { padding: 1.2rem 2rem 0.8rem; border-bottom: 1px solid var(--line); background: var(--bg-alt); }
header h1 { margin: 0 0 0.3rem; font-size: 1.6rem; }
header .meta { color: var(--muted); font-size: 0.9rem; }
header .meta span + span::before { content: " · "; }
main { max-width: 1160px; margin: 0 auto; padding: 1rem 2rem 3rem; }
nav.toc { margin: 1rem 0 1.5rem; padding: 0.6rem 1rem; border: 1px solid var(--line); border-radius: 6px; font-size: 0.92rem; }
nav.toc ul { margin: 0.2rem 0; padding-left: 1.2rem; }
h2 { margin: 2.2rem 0 0.6rem; padding-bottom: 0.25rem; border-bottom: 2px solid var(--accent); font-size: 1.35rem; }
h3 { margin: 1.6rem 0 0.5rem; font-size: 1.1rem; }
a { color: var(--accent); }
pre { background: var(--bg-alt); border: 1px solid var(--line); border-radius: 6px; padding: 0.8rem 1rem; overflow: auto; max-height: 32rem; font-size: 0.85rem; }
code, .key { font-family: ui-monospace, "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.88em; }
.table-wrap { overflow-x: auto; margin: 0.4rem 0 1rem; }
table { border-collapse: collapse; font-size: 0.88rem; font-variant-numeric: tabular-nums; }
th, td { padding: 0.25rem 0.7rem; border-bottom: 1px solid var(--line); text-align: left; vertical-align: top; white-space: nowrap; }
th { background: var(--bg-alt); font-weight: 600; }
td.num { text-align: right; }
tr.gap td { text-align: center; color: var(--muted); font-style: italic; background: #fff; }
tbody tr:nth-child(even) { background: #fafbfc; }
.note { color: var(--muted); font-size: 0.88rem; margin: 0.2rem 0 0.8rem; }
.warnings { background: var(--warn-bg); border-left: 4px solid var(--warn-line); padding: 0.5rem 1rem; border-radius: 4px; margin: 0.6rem 0 1rem; }
.warnings ul { margin: 0.3rem 0; padding-left: 1.2rem; }
.unit { font-weight: normal; font-size: 0.82em; }
table.results th[scope=row] { text-align: left; }
.ok { color: #00795a; }
figure { margin: 1.2rem 0 2rem; }
figure .plot { border: 1px solid var(--line); border-radius: 6px; padding: 0.4rem; background: #fff; text-align: center; }
figure svg, figure img { width: 100%; max-width: 960px; height: auto; display: block; margin: 0 auto; }
figcaption { margin-top: 0.4rem; font-size: 0.92rem; }
figcaption .file { color: var(--muted); font-size: 0.85rem; }
footer { color: var(--muted); font-size: 0.85rem; border-top: 1px solid var(--line); padding: 1rem 2rem; text-align: center; }
@media print { nav.toc { display: none; } figure { break-inside: avoid; } }
"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc4648_vectors() {
        for (i, o) in [("", ""), ("f", "Zg=="), ("fo", "Zm8="), ("foo", "Zm9v"), ("foob", "Zm9vYg=="), ("fooba", "Zm9vYmE="), ("foobar", "Zm9vYmFy")] {
            assert_eq!(base64(i.as_bytes()), o);
        }
    }

    #[test]
    fn numbers_and_escaping() {
        assert_eq!(fmt_number(3.0), "3");
        assert_eq!(fmt_number(0.1 + 0.2), "0.3");
        assert_eq!(fmt_number(1.234_567_89), "1.23457");
        assert_eq!(fmt_number(1.5e-7), "1.5e-7");
        assert_eq!(fmt_number(f64::NAN), "NaN");
        assert_eq!(esc("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
        assert_eq!(anchor("variant_a/Torque (N m)"), "variant-a-torque-n-m");
    }
}

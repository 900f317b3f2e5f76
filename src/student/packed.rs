//! A student's code in a permalink: raw deflate (RFC 1951), then base64url without padding
//! (RFC 4648 §5), so that a page of code fits a URL and any zlib can read it back
//! (`zlib.decompress(data, -15)` in Python).

/// The longest code a link carries, in bytes, unpacked: longer is refused rather than
/// inflated (a link is text anyone can write).
pub const MOST: usize = 64 * 1024;

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

/// `code` packed for a link's `code=` field.
pub fn pack(code: &str) -> String {
    let deflated = miniz_oxide::deflate::compress_to_vec(code.as_bytes(), 9);
    let mut out = String::with_capacity(deflated.len().div_ceil(3) * 4);
    for chunk in deflated.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        for k in 0..=chunk.len() {
            out.push(ALPHABET[(n >> (18 - 6 * k) & 63) as usize] as char);
        }
    }
    out
}

/// The code [`pack`] packed, or why it cannot be read.
pub fn unpack(text: &str) -> Result<String, String> {
    let bad = || "the code in the link is not one the app wrote (it may have been cut short)";
    let mut bytes = Vec::with_capacity(text.len() * 3 / 4);
    let (mut n, mut bits) = (0u32, 0);
    for c in text.bytes() {
        let v = ALPHABET.iter().position(|&a| a == c).ok_or_else(bad)? as u32;
        n = n << 6 | v;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            bytes.push((n >> bits) as u8);
            n &= (1 << bits) - 1;
        }
    }
    // A lone sixth of a byte cannot be the end of whole bytes.
    if text.len() % 4 == 1 {
        return Err(bad().to_owned());
    }
    let inflated =
        miniz_oxide::inflate::decompress_to_vec_with_limit(&bytes, MOST).map_err(|e| {
            if matches!(e.status, miniz_oxide::inflate::TINFLStatus::HasMoreOutput) {
                format!("the code in the link is longer than {} KB", MOST / 1024)
            } else {
                bad().to_owned()
            }
        })?;
    String::from_utf8(inflated).map_err(|_| bad().to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn code_comes_back_as_it_was() {
        for code in [
            "",
            "x",
            "plot(1, 2);",
            "let é = \"ünïcode ⌈x⌉\";\n\tplot(é, 3)\r\n",
            include_str!("solutions/dda-line.rhai"),
            include_str!("solutions/refract.rhai"),
        ] {
            let packed = pack(code);
            assert!(packed.bytes().all(|b| ALPHABET.contains(&b)), "{packed}");
            assert_eq!(unpack(&packed).as_deref(), Ok(code));
        }
    }

    #[test]
    fn a_page_of_code_packs_small() {
        let page = include_str!("solutions/triangle-fill.rhai");
        assert!(
            pack(page).len() < page.len(),
            "{} vs {}",
            pack(page).len(),
            page.len()
        );
    }

    #[test]
    fn base64url_is_rfc_4648() {
        // The deflate of "" is the two bytes 03 00 ("AwA" in base64url, unpadded).
        assert_eq!(pack(""), "AwA");
        assert_eq!(unpack("AwA").as_deref(), Ok(""));
    }

    #[test]
    fn garbage_and_bombs_are_refused() {
        for text in ["!!!!", "A", "AwA=", "zzzz", "AwAx="] {
            assert!(unpack(text).is_err(), "{text}");
        }
        // A megabyte of one letter packs to little but unpacks past the limit.
        let bomb = pack(&"a".repeat(1 << 20));
        let e = unpack(&bomb).expect_err("past the limit");
        assert!(e.contains("longer than 64 KB"), "{e}");
        // Cut short: the end of the stream is missing.
        let whole = pack(include_str!("solutions/dda-line.rhai"));
        assert!(unpack(&whole[..whole.len() / 2]).is_err());
    }
}

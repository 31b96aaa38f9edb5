//! The packaged FMUs are tidy (issue 13): the binaries in `target/fmu/*.fmu` carry no debug info
//! and no symbol table, each zips to within the budget, and the debug info they were stripped of
//! is kept in `target/fmu/debug/` (their `.gnu_debuglink` names it and matches its CRC, and it is
//! also filed under their build ID) for backtraces. `fmi2_packaged` runs the same binaries.

use std::io::Read as _;
use std::path::PathBuf;

/// Issue 13's goal for one FMU, zipped, taken here for its Linux binary alone (the other
/// entries are a few kB; a Windows binary has its own budget): 1 MB.
const ZIPPED_BINARY_BUDGET: u64 = 1_000_000;

#[test]
fn packaged_binaries_carry_no_debug_info_and_their_debug_info_is_kept() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(root.join("target/fmu"))
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    fmus.retain(|p| p.extension().is_some_and(|e| e == "fmu"));
    fmus.sort();
    if fmus.is_empty() {
        println!("note: no target/fmu/*.fmu (run `cargo xtask fmu`); skipping");
        return;
    }
    let debug_dir = root.join("target/fmu/debug");
    for fmu in &fmus {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
        let names: Vec<String> = (0..zip.len())
            .map(|i| zip.by_index(i).unwrap().name().unwrap().to_string())
            .filter(|n| n.starts_with("binaries/linux64/"))
            .collect();
        assert_eq!(names.len(), 1, "{}: {names:?}", fmu.display());
        let mut entry = zip.by_name(&names[0]).unwrap();
        let zipped = entry.compressed_size();
        let mut bin = Vec::new();
        entry.read_to_end(&mut bin).unwrap();
        let what = format!("{} {}", fmu.display(), names[0]);
        assert!(
            zipped <= ZIPPED_BINARY_BUDGET,
            "{what}: {zipped} bytes zipped"
        );
        let sections = elf_sections(&bin).unwrap_or_else(|| panic!("{what}: not a 64-bit ELF"));
        let has = |n: &str| sections.iter().any(|s| s.name == n);
        for s in &sections {
            assert!(
                !s.name.starts_with(".debug") && s.name != ".symtab" && s.name != ".strtab",
                "{what}: still has {}",
                s.name
            );
        }
        assert!(
            has(".dynsym"),
            "{what}: no dynamic symbols (the FMI exports)"
        );
        let (file, crc) = debuglink(&bin, &sections).unwrap_or_else(|| panic!("{what}: no link"));
        let debug_file = debug_dir.join(&file);
        let debug = std::fs::read(&debug_file)
            .unwrap_or_else(|e| panic!("{what}: {}: {e}", debug_file.display()));
        assert_eq!(crc32(&debug), crc, "{what}: {} is not its debug info", file);
        let debug_sections = elf_sections(&debug).unwrap();
        for n in [".debug_info", ".debug_line"] {
            assert!(
                debug_sections.iter().any(|s| s.name == n),
                "{}: no {n}",
                debug_file.display()
            );
        }
        let id = build_id(&bin, &sections).unwrap_or_else(|| panic!("{what}: no build ID"));
        assert_eq!(build_id(&debug, &debug_sections).as_ref(), Some(&id));
        let by_id = debug_dir
            .join(".build-id")
            .join(&id[..2])
            .join(format!("{}.debug", &id[2..]));
        assert_eq!(
            std::fs::read(&by_id).ok(),
            Some(debug),
            "{}",
            by_id.display()
        );
    }
}

/// A section of an ELF file: name, contents' offset and size in the file.
struct Section {
    name: String,
    offset: usize,
    size: usize,
}

impl Section {
    fn bytes<'a>(&self, elf: &'a [u8]) -> Option<&'a [u8]> {
        elf.get(self.offset..self.offset.checked_add(self.size)?)
    }
}

/// The section headers of a 64-bit little-endian ELF file (ELF-64 object file format: the
/// header's e_shoff at 0x28, e_shentsize, e_shnum, e_shstrndx at 0x3a..0x40; a section
/// header's sh_name at 0, sh_offset at 0x18, sh_size at 0x20).
fn elf_sections(elf: &[u8]) -> Option<Vec<Section>> {
    if elf.get(..6)? != b"\x7fELF\x02\x01" {
        return None;
    }
    let shoff = le(elf, 0x28, 8)?;
    let shentsize = le(elf, 0x3a, 2)?;
    let shnum = le(elf, 0x3c, 2)?;
    let header = |i: usize| elf.get(shoff + i * shentsize..shoff + (i + 1) * shentsize);
    let strtab = header(le(elf, 0x3e, 2)?)?;
    let names = elf.get(le(strtab, 0x18, 8)?..le(strtab, 0x18, 8)? + le(strtab, 0x20, 8)?)?;
    (0..shnum)
        .map(|i| {
            let h = header(i)?;
            let name = names.get(le(h, 0, 4)?..)?;
            let name = &name[..name.iter().position(|&b| b == 0)?];
            Some(Section {
                name: String::from_utf8_lossy(name).into_owned(),
                offset: le(h, 0x18, 8)?,
                size: le(h, 0x20, 8)?,
            })
        })
        .collect()
}

/// The little-endian unsigned integer of `n` bytes at `at`.
fn le(b: &[u8], at: usize, n: usize) -> Option<usize> {
    let bytes = b.get(at..at + n)?;
    Some(
        bytes
            .iter()
            .rev()
            .fold(0u64, |acc, &x| (acc << 8) | u64::from(x)) as usize,
    )
}

/// The `.gnu_debuglink` section: the debug file's name (NUL-terminated, padded to 4 bytes),
/// then the CRC-32 of that file.
fn debuglink(elf: &[u8], sections: &[Section]) -> Option<(String, u32)> {
    let link = sections
        .iter()
        .find(|s| s.name == ".gnu_debuglink")?
        .bytes(elf)?;
    let end = link.iter().position(|&b| b == 0)?;
    let crc_at = (end + 1).div_ceil(4) * 4;
    let name = String::from_utf8(link[..end].to_vec()).ok()?;
    Some((name, le(link, crc_at, 4)? as u32))
}

/// The hex GNU build ID (the `NT_GNU_BUILD_ID` note: namesz, descsz, type, the name padded to 4
/// bytes, the ID).
fn build_id(elf: &[u8], sections: &[Section]) -> Option<String> {
    let note = sections
        .iter()
        .find(|s| s.name == ".note.gnu.build-id")?
        .bytes(elf)?;
    let (namesz, descsz) = (le(note, 0, 4)?, le(note, 4, 4)?);
    let desc = 12 + namesz.div_ceil(4) * 4;
    let id = note.get(desc..desc + descsz)?;
    Some(id.iter().map(|b| format!("{b:02x}")).collect())
}

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320): the checksum `.gnu_debuglink` holds.
fn crc32(data: &[u8]) -> u32 {
    !data.iter().fold(!0u32, |crc, &b| {
        (0..8).fold(crc ^ u32::from(b), |c, _| {
            (c >> 1) ^ (0xEDB8_8320 & (c & 1).wrapping_neg())
        })
    })
}

#[test]
fn crc32_of_the_check_string_is_the_standard_one() {
    // The CRC-32 check value of "123456789" (the catalogue's `check` for CRC-32/ISO-HDLC).
    assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
}

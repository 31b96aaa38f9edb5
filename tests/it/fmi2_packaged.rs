//! The packaged `target/fmu/<modelIdentifier>.fmu` files (built by `cargo xtask fmu`, which
//! `cargo xtask test` runs before the Rust tests): unzipped, loaded through their C ABI with
//! libloading, stepped through the default experiment, compared with the engine.

use crate::fmi2_support::*;
use screwfmu::fmi2::description;
use screwfmu::sim::MechanismKind;
use screwfmu::variables::VariableTable;
use std::io::Read as _;
use std::path::PathBuf;

/// Same arithmetic as the reference, compiled in release instead of the test profile: only
/// rounding can differ.
const PACKAGED_TOL: f64 = 1e-12;

#[test]
fn packaged_fmus_load_and_step_through_their_c_abi() {
    for kind in MechanismKind::ALL {
        check(kind);
    }
}

fn check(kind: MechanismKind) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mech = kind.mechanism();
    let id = mech.model_identifier.clone();
    let fmu = root.join(format!("target/fmu/{id}.fmu"));
    if !fmu.exists() {
        println!(
            "note: {} not packaged (run `cargo xtask fmu`); skipping",
            fmu.display()
        );
        return;
    }
    let table = VariableTable::new(mech.clone());
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    assert_eq!(
        xml,
        description::render(&table),
        "{id} is stale: re-run cargo xtask fmu"
    );
    let dir = std::env::temp_dir().join(format!("screwfmu-packaged-{id}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let so = dir.join(format!("{id}.so"));
    let mut bin = Vec::new();
    zip.by_name(&format!("binaries/linux64/{id}.so"))
        .unwrap()
        .read_to_end(&mut bin)
        .unwrap();
    std::fs::write(&so, bin).unwrap();
    // SAFETY: loading our own FMU binary, whose initializers are Rust's (no side effects).
    let lib = unsafe { libloading::Library::new(&so) }.unwrap();
    let api = Api::load(&lib).unwrap();
    let c = instantiate(&api, &description::guid(&table), None);
    assert!(!c.is_null(), "{id}");
    let outs = real_outputs(&table);
    let vrs: Vec<u32> = outs.iter().map(|o| o.0).collect();
    let grid = grid(&mech);
    let rows = run_abi(&api, c, &table, &grid, mech.scenario.as_ref(), &[], &vrs);
    // SAFETY: live instance, freed once.
    unsafe { (api.free_instance)(c) };
    let reference = reference(&mech, &mech.default_values(), &grid);
    for (t, (row, r)) in grid.iter().zip(rows.iter().zip(&reference)) {
        for (x, (_, slot, name)) in row.iter().zip(&outs) {
            assert!(
                close(*x, r[*slot], PACKAGED_TOL),
                "{id} t = {t}: {name} {x} vs {}",
                r[*slot]
            );
        }
    }
    // A packaged binary serves the model its resources/model.toml names: given the FMU's
    // resource location, the other models' GUIDs are refused; without one it serves them all.
    let uri = packaged_resources(&mut zip, &dir);
    let own = instantiate_at(&api, &description::guid(&table), Some(&uri));
    assert!(
        !own.is_null(),
        "{id} refused its own GUID with its resources"
    );
    // SAFETY: live instance, freed once.
    unsafe { (api.free_instance)(own) };
    for other in MechanismKind::ALL.into_iter().filter(|k| *k != kind) {
        let g = description::guid(&VariableTable::new(other.mechanism()));
        assert!(
            instantiate_at(&api, &g, Some(&uri)).is_null(),
            "{id} accepted {g} with its resources"
        );
        let c = instantiate_at(&api, &g, None);
        assert!(!c.is_null(), "{id} refused {g} without resources");
        // SAFETY: live instance, freed once.
        unsafe { (api.free_instance)(c) };
    }
    drop(lib);
    let _ = std::fs::remove_dir_all(dir);
}

//! The FMI handle table: what `fmi2Component` and `fmi2FMUstate` are to the host.
//!
//! The host never gets a pointer into the FMU. It gets a [`Handle`]: an index into one
//! process-wide table of slots, the slot's generation when the object was stored, and the kind
//! of object (instance or FMU state), packed into the pointer-sized value with a tag that is
//! drawn at random once per loaded copy of this library (the way rapier and slotmap hand out
//! handles). Every value the host passes back is decoded and checked against the table —
//! tag, kind, index, generation, that the slot holds an object of that kind — before anything
//! is touched, so a NULL, freed, stale, made-up or foreign value is an error, never a memory
//! access. Nothing else in the FMU is global; why this table is (ARCHITECTURE.md): a handle
//! must stay checkable after its object is gone, so the table outlives every instance.
//!
//! # Layout of a handle (64 bits)
//! `tag:16 | kind:1 | generation:23 | index:24`. The tag is never below 0x0100 nor 0xFFFF, so
//! no canonical user-space or kernel pointer (x86-64, also with 5-level paging; AArch64) is
//! ever mistaken for a handle; another FMU's handles (another copy of this library, with its
//! own table) carry another tag (a collision has probability 1/65 000, and even then the
//! handle is only checked against this table: never a wrong memory access).
//!
//! # Locking
//! Each slot has its own mutex, held for the duration of one FMI call on the instance in it:
//! calls on different instances never wait for each other, and a host that calls one
//! instance from two threads at once (which FMI 2.0 forbids) has its calls run one after the
//! other. No host code runs while a slot is locked (the guard delivers log records after
//! unlocking), so a call never waits for itself. An FMU state is locked *inside* a call on its
//! instance with [`lock_nested`], which never waits: a slot that is busy cannot be a state of
//! the calling instance (only that instance's calls use its states), so waiting could only
//! deadlock on a forged handle. Allocation and release of slots take a short global lock
//! (never during a call's work): the slot's own lock is taken inside it, never the other way.
//!
//! The first [`STATIC_SLOTS`] slots are static, so a host with up to that many live instances
//! and states allocates nothing here (and nothing is left behind when the library is unloaded);
//! more slots come in chunks that double in size and live until the process ends.

use super::guard::Component;
use super::unit::FmuState;
use std::ffi::c_void;
use std::hash::BuildHasher as _;
use std::sync::atomic::{AtomicPtr, Ordering};
use std::sync::{Mutex, MutexGuard, OnceLock, PoisonError, TryLockError};

// Handles are 64-bit values carried in a pointer.
const _: () = assert!(
    usize::BITS == 64,
    "the handle layout assumes 64-bit pointers"
);

const INDEX_BITS: u32 = 24;
const GEN_BITS: u32 = 23;
const KIND_SHIFT: u32 = INDEX_BITS + GEN_BITS;
const TAG_SHIFT: u32 = 48;
const INDEX_MASK: u64 = (1 << INDEX_BITS) - 1;
const GEN_MASK: u64 = (1 << GEN_BITS) - 1;
/// The generation a slot gets when it has been reused `2^23` times: it is then retired (never
/// handed out again), so no generation ever repeats in a slot.
const RETIRED: u32 = 1 << GEN_BITS;
/// The most slots the table can hold (live objects plus retired slots).
pub const MAX_SLOTS: u32 = 1 << INDEX_BITS;
/// log2 of [`STATIC_SLOTS`].
const STATIC_BITS: u32 = 8;
/// Slots that need no allocation (see the module docs).
pub const STATIC_SLOTS: usize = 1 << STATIC_BITS;
/// Heap chunks: chunk `c` (1-based) holds the indices `[2^(7+c), 2^(8+c))`.
const CHUNKS: usize = (INDEX_BITS - STATIC_BITS) as usize;
/// End of the free list.
const NONE: u32 = u32::MAX;

/// What a handle names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// An `fmi2Component`.
    Instance,
    /// An `fmi2FMUstate`.
    State,
}

/// A checked reference into the table (see the module docs for its layout).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Handle {
    kind: Kind,
    index: u32,
    generation: u32,
}

/// Why a host value is not a live handle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Invalid {
    /// NULL.
    Null,
    /// Not a handle of this FMU: made up, a pointer, or another FMU's handle.
    Foreign,
    /// A handle of the other kind (an FMU state given as an instance, or the reverse).
    WrongKind,
    /// Its object was freed.
    Freed,
    /// Looks like one of this FMU's handles, but was never handed out.
    NeverIssued,
    /// The slot is in use by another call (only from [`lock_nested`]).
    Busy,
}

impl Invalid {
    /// What the host passed as a handle of `expected`, in words.
    pub fn describe(self, expected: Kind) -> String {
        let what = match expected {
            Kind::Instance => "the fmi2Component",
            Kind::State => "the fmi2FMUstate",
        };
        match self {
            Invalid::Null => format!("{what} is NULL"),
            Invalid::Foreign => {
                format!("{what} is not one of this FMU's (made up, or another FMU's)")
            }
            Invalid::WrongKind => match expected {
                Kind::State => format!("{what} is an fmi2Component, not an FMU state"),
                Kind::Instance => format!("{what} is an fmi2FMUstate, not an instance"),
            },
            Invalid::Freed => format!("{what} was freed"),
            Invalid::NeverIssued => format!("{what} was never handed out by this FMU"),
            Invalid::Busy => format!("{what} is in use by a call on another thread"),
        }
    }
}

/// The random tag of this copy of the library (drawn at its first handle).
fn tag() -> u64 {
    static TAG: OnceLock<u64> = OnceLock::new();
    *TAG.get_or_init(|| {
        // RandomState is seeded from the operating system's random source.
        let r = std::hash::RandomState::new().hash_one(0x5c5e_f3c0_u32);
        // Into [0x0100, 0xFF00): never a user-space or kernel pointer's top bits.
        0x0100 + r % 0xFE00
    })
}

impl Handle {
    /// The value the host holds.
    pub fn to_raw(self) -> *mut c_void {
        let kind = match self.kind {
            Kind::Instance => 0,
            Kind::State => 1,
        };
        let v = (tag() << TAG_SHIFT)
            | (kind << KIND_SHIFT)
            | (u64::from(self.generation) << INDEX_BITS)
            | u64::from(self.index);
        // A handle is an integer; the host never dereferences it, nor does the FMU.
        std::ptr::without_provenance_mut(v as usize)
    }

    /// Decodes a host value as a handle of `kind` (nothing is looked up yet).
    pub fn from_raw(p: *mut c_void, kind: Kind) -> Result<Handle, Invalid> {
        let v = p.addr() as u64;
        if v == 0 {
            return Err(Invalid::Null);
        }
        if v >> TAG_SHIFT != tag() {
            return Err(Invalid::Foreign);
        }
        let found = if (v >> KIND_SHIFT) & 1 == 0 {
            Kind::Instance
        } else {
            Kind::State
        };
        if found != kind {
            return Err(Invalid::WrongKind);
        }
        Ok(Handle {
            kind,
            index: (v & INDEX_MASK) as u32,
            generation: ((v >> INDEX_BITS) & GEN_MASK) as u32,
        })
    }
}

/// What a slot holds.
pub enum Object {
    /// Nothing; the next free slot's index (or `NONE`).
    Vacant(u32),
    /// An instance.
    Instance(Box<Component>),
    /// An FMU state saved by the instance `owner`.
    State {
        /// The instance that saved it (only it may use it).
        owner: Handle,
        /// The state.
        state: FmuState,
    },
}

impl Object {
    fn kind(&self) -> Option<Kind> {
        match self {
            Object::Vacant(_) => None,
            Object::Instance(_) => Some(Kind::Instance),
            Object::State { .. } => Some(Kind::State),
        }
    }
}

struct Entry {
    generation: u32,
    object: Object,
}

/// One slot, on its own cache line (two threads working on two instances never share one).
#[repr(align(64))]
struct Slot(Mutex<Entry>);

impl Slot {
    const fn new() -> Self {
        Slot(Mutex::new(Entry {
            generation: 0,
            object: Object::Vacant(NONE),
        }))
    }
}

static FIRST: [Slot; STATIC_SLOTS] = [const { Slot::new() }; STATIC_SLOTS];
static HEAP: [AtomicPtr<Slot>; CHUNKS] = [const { AtomicPtr::new(std::ptr::null_mut()) }; CHUNKS];

/// Free-list head and the first index never used.
struct Alloc {
    head: u32,
    next: u32,
}

static ALLOC: Mutex<Alloc> = Mutex::new(Alloc {
    head: NONE,
    next: 0,
});

/// Chunk number (1-based) and offset of a heap index (`index >= STATIC_SLOTS`).
fn chunk_of(index: u32) -> (usize, usize) {
    let high = 31 - index.leading_zeros();
    let c = (high - STATIC_BITS + 1) as usize;
    (c, (index - (1 << high)) as usize)
}

fn slot(index: u32) -> Option<&'static Slot> {
    if let Some(s) = FIRST.get(index as usize) {
        return Some(s);
    }
    if index >= MAX_SLOTS {
        return None;
    }
    let (c, offset) = chunk_of(index);
    let base = HEAP.get(c - 1)?.load(Ordering::Acquire);
    if base.is_null() {
        return None;
    }
    // SAFETY: a non-null chunk pointer was stored (Release, after the chunk was fully built)
    // by `grow` from a leaked `Box<[Slot]>` of `2^(7+c)` slots that is never freed, and
    // `offset < 2^(7+c)` by `chunk_of`.
    Some(unsafe { &*base.add(offset) })
}

/// Makes sure the slot `index` exists (called with [`ALLOC`] held, so chunks are built once).
fn grow(index: u32) -> bool {
    if (index as usize) < STATIC_SLOTS {
        return true;
    }
    let (c, _) = chunk_of(index);
    let Some(cell) = HEAP.get(c - 1) else {
        return false;
    };
    if cell.load(Ordering::Acquire).is_null() {
        let len = 1usize << (STATIC_BITS + c as u32 - 1);
        let chunk: Box<[Slot]> = (0..len).map(|_| Slot::new()).collect();
        cell.store(Box::leak(chunk).as_mut_ptr(), Ordering::Release);
    }
    true
}

fn lock_entry(s: &'static Slot) -> MutexGuard<'static, Entry> {
    // A slot is only poisoned if our own bookkeeping panicked while holding it: the entry is
    // still consistent (every write to it is a single assignment).
    s.0.lock().unwrap_or_else(PoisonError::into_inner)
}

/// Stores `object` (of `kind`) in a free slot. `Err` gives the object back when the table is
/// full ([`MAX_SLOTS`]).
pub fn insert(kind: Kind, object: Object) -> Result<Handle, Object> {
    let mut a = ALLOC.lock().unwrap_or_else(PoisonError::into_inner);
    let mut index = NONE;
    if a.head != NONE
        && let Some(s) = slot(a.head)
    {
        let e = lock_entry(s);
        if let Object::Vacant(next) = e.object {
            index = a.head;
            a.head = next;
        } else {
            // Cannot happen (only vacant slots are linked); drop the list rather than trust it.
            a.head = NONE;
        }
    }
    if index == NONE {
        if a.next >= MAX_SLOTS || !grow(a.next) {
            return Err(object);
        }
        index = a.next;
        a.next += 1;
    }
    let Some(s) = slot(index) else {
        return Err(object);
    };
    let mut e = lock_entry(s);
    e.object = object;
    Ok(Handle {
        kind,
        index,
        generation: e.generation,
    })
}

/// A locked slot holding a live object of the handle's kind.
pub struct Locked {
    entry: MutexGuard<'static, Entry>,
    index: u32,
}

impl Locked {
    /// The object (never `Vacant`).
    pub fn object(&mut self) -> &mut Object {
        &mut self.entry.object
    }

    /// Removes the object: the slot's generation moves on (every handle to it is now freed),
    /// and the slot goes back to the free list (or is retired).
    pub fn take(mut self) -> Object {
        let object = std::mem::replace(&mut self.entry.object, Object::Vacant(NONE));
        self.entry.generation += 1;
        let reuse = self.entry.generation < RETIRED;
        let index = self.index;
        drop(self);
        if reuse && let Some(s) = slot(index) {
            let mut a = ALLOC.lock().unwrap_or_else(PoisonError::into_inner);
            let mut e = lock_entry(s);
            e.object = Object::Vacant(a.head);
            a.head = index;
        }
        object
    }
}

fn check(entry: MutexGuard<'static, Entry>, h: Handle) -> Result<Locked, Invalid> {
    if entry.generation != h.generation {
        return Err(if h.generation < entry.generation {
            Invalid::Freed
        } else {
            Invalid::NeverIssued
        });
    }
    match entry.object.kind() {
        Some(k) if k == h.kind => Ok(Locked {
            entry,
            index: h.index,
        }),
        // The generation is the slot's next one: nothing was handed out with it yet.
        None => Err(Invalid::NeverIssued),
        // Same generation, other kind: forged (a real handle's kind bit matches its slot).
        Some(_) => Err(Invalid::NeverIssued),
    }
}

/// Locks the slot of `h`, waiting while another thread's call holds it.
pub fn lock(h: Handle) -> Result<Locked, Invalid> {
    let s = slot(h.index).ok_or(Invalid::NeverIssued)?;
    check(lock_entry(s), h)
}

/// Locks the slot of `h` from inside a call on the instance `holder` (whose slot the caller
/// holds), without waiting (see the module docs).
pub fn lock_nested(h: Handle, holder: Handle) -> Result<Locked, Invalid> {
    if h.index == holder.index {
        return Err(Invalid::NeverIssued);
    }
    let s = slot(h.index).ok_or(Invalid::NeverIssued)?;
    let entry = match s.0.try_lock() {
        Ok(e) => e,
        Err(TryLockError::Poisoned(p)) => p.into_inner(),
        Err(TryLockError::WouldBlock) => return Err(Invalid::Busy),
    };
    check(entry, h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::Instance;
    use crate::fmi2::unit::Unit;
    use crate::sim::MechanismKind;

    fn state() -> FmuState {
        Unit::get_state(&Instance::new(
            "t",
            MechanismKind::TripleSle.mechanism(),
            None,
            false,
        ))
    }

    fn owner() -> Handle {
        Handle {
            kind: Kind::Instance,
            index: 0,
            generation: 0,
        }
    }

    #[test]
    fn chunks_tile_the_index_space() {
        assert_eq!(chunk_of(256), (1, 0));
        assert_eq!(chunk_of(511), (1, 255));
        assert_eq!(chunk_of(512), (2, 0));
        assert_eq!(
            chunk_of(MAX_SLOTS - 1),
            (CHUNKS, (MAX_SLOTS / 2 - 1) as usize)
        );
    }

    #[test]
    fn raw_values_round_trip_and_pointers_are_foreign() {
        let h = Handle {
            kind: Kind::State,
            index: 123_456,
            generation: 77,
        };
        assert_eq!(Handle::from_raw(h.to_raw(), Kind::State), Ok(h));
        assert_eq!(
            Handle::from_raw(h.to_raw(), Kind::Instance),
            Err(Invalid::WrongKind)
        );
        let x = 5u8;
        let p = (&raw const x).cast_mut().cast::<c_void>();
        assert_eq!(Handle::from_raw(p, Kind::Instance), Err(Invalid::Foreign));
        assert_eq!(
            Handle::from_raw(std::ptr::null_mut(), Kind::State),
            Err(Invalid::Null)
        );
        let kernel = std::ptr::without_provenance_mut(0xFFFF_8000_0000_1000);
        assert_eq!(
            Handle::from_raw(kernel, Kind::Instance),
            Err(Invalid::Foreign)
        );
    }

    #[test]
    fn a_taken_slot_frees_its_handles_and_comes_back_with_a_new_generation() {
        let object = Object::State {
            owner: owner(),
            state: state(),
        };
        let Ok(h) = insert(Kind::State, object) else {
            panic!("table full")
        };
        let Ok(l) = lock(h) else { panic!("not live") };
        assert!(matches!(l.take(), Object::State { .. }));
        assert_eq!(lock(h).err(), Some(Invalid::Freed));
        let later = Handle {
            generation: h.generation + 1_000_000,
            ..h
        };
        assert_eq!(lock(later).err(), Some(Invalid::NeverIssued));
        // Thousands of live objects: the heap chunks, then every one freed again.
        let many: Vec<Handle> = (0..3 * STATIC_SLOTS)
            .map(|_| {
                let object = Object::State {
                    owner: owner(),
                    state: state(),
                };
                insert(Kind::State, object).unwrap_or_else(|_| panic!("table full"))
            })
            .collect();
        for m in &many {
            assert!(lock(*m).is_ok());
            assert_eq!(lock_nested(*m, *m).err(), Some(Invalid::NeverIssued));
        }
        for m in many {
            let Ok(l) = lock(m) else { panic!("not live") };
            drop(l.take());
            assert_eq!(lock(m).err(), Some(Invalid::Freed));
        }
    }

    #[test]
    fn a_busy_slot_is_not_waited_for_from_inside_a_call() {
        let object = Object::State {
            owner: owner(),
            state: state(),
        };
        let Ok(h) = insert(Kind::State, object) else {
            panic!("table full")
        };
        let held = lock(h);
        assert!(held.is_ok());
        assert_eq!(lock_nested(h, owner()).err(), Some(Invalid::Busy));
        drop(held);
        let Ok(l) = lock_nested(h, owner()) else {
            panic!("free now")
        };
        drop(l.take());
    }
}

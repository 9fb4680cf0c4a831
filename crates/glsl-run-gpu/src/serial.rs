//! One thread at a time on a GL device: why and how.
//!
//! wgpu-hal's GL backend guards the device's one EGL context with a lock that it waits on for
//! 6 seconds and then panics ("Could not lock adapter context. This is most-likely a deadlock.",
//! `CONTEXT_LOCK_TIMEOUT_SECS` in wgpu-hal's `gles/egl.rs`). Nearly every call that reaches the
//! hal takes that lock: creating and destroying buffers, textures, samplers and pipelines,
//! mapping, every `Queue::submit`, every `Device::poll`. A poll that waits holds it while the
//! driver finishes (up to about 2 s per `glClientWaitSync`, and llvmpipe's draws queue behind one
//! another), so two threads drawing on one device on a loaded machine can keep each other out
//! for more than 6 seconds, and one of them panics. `glsl-run test --jobs 2` did.
//!
//! So a GL device is reached through [`Serialised`]: its `wgpu::Device` and `wgpu::Queue` are
//! private to this module, and [`Serialised::hold`] is the only way to them. On GL it takes a
//! lock that waits as long as it must (no timeout, no panic); the hal's own lock is then only
//! ever asked for by the one thread that holds ours, and never waited on. On Vulkan (lavapipe and
//! GPU drivers are thread-safe) `hold` takes nothing.
//!
//! Drops reach the hal too: a buffer, texture or pipeline whose last reference goes is destroyed
//! at once, under the context lock. So every wgpu object this crate keeps beyond one call lives
//! in an [`OnDevice`]. Dropping one never touches wgpu: on GL it puts its object on the device's
//! release list, and the next `hold` (or the `Gpu`'s own drop) frees the objects that nothing
//! else refers to any more, while it holds the lock. Objects made and dropped within one call
//! (encoders, views, command buffers, the read-back buffer) are dropped before that call's
//! [`Held`] is.

use parking_lot::{Mutex, ReentrantMutex, ReentrantMutexGuard};
use std::any::Any;
use std::sync::Arc;

/// What a GL device's threads share: the lock, and the objects waiting to be freed under it.
struct GlSerial {
    /// Reentrant, so that a call made while holding it (a public method calling another) cannot
    /// deadlock its own thread.
    lock: ReentrantMutex<()>,
    /// Objects whose [`OnDevice`] owner was dropped, each at most once (by address).
    released: Mutex<Vec<Arc<dyn Any + Send + Sync>>>,
}

impl GlSerial {
    /// Frees the released objects that nothing but the release list refers to. Called with the
    /// lock held.
    fn free_released(&self) {
        loop {
            let dead: Vec<Arc<dyn Any + Send + Sync>> = {
                let mut list = self.released.lock();
                // A count of one is the list's own reference: no other can appear, since clones
                // come from references and the list's is behind this mutex.
                let (dead, live): (Vec<_>, Vec<_>) = list.drain(..).partition(|object| Arc::strong_count(object) == 1);
                *list = live;
                dead
            };
            if dead.is_empty() {
                return;
            }
            // Dropped outside the list's mutex: an object may own `OnDevice`s that release more.
            drop(dead);
        }
    }
}

/// Whether (and how) a device's calls are serialised; cloned into every [`OnDevice`].
#[derive(Clone)]
pub(crate) struct Serial(Option<Arc<GlSerial>>);

impl Serial {
    fn new(serialise: bool) -> Serial {
        Serial(serialise.then(|| Arc::new(GlSerial { lock: ReentrantMutex::new(()), released: Mutex::new(Vec::new()) })))
    }

    fn lock(&self) -> Option<ReentrantMutexGuard<'_, ()>> {
        let shared = self.0.as_ref()?;
        let guard = shared.lock.lock();
        shared.free_released();
        Some(guard)
    }

    /// Hands an object to the release list (GL) instead of dropping the caller's reference to it
    /// outside the lock.
    fn release(&self, object: &Arc<dyn Any + Send + Sync>) {
        let Some(shared) = &self.0 else { return };
        let mut list = shared.released.lock();
        if !list.iter().any(|o| std::ptr::addr_eq(Arc::as_ptr(o), Arc::as_ptr(object))) {
            list.push(object.clone());
        }
    }
}

/// A device and its queue that can only be reached through [`Serialised::hold`].
pub(crate) struct Serialised {
    device: wgpu::Device,
    queue: wgpu::Queue,
    serial: Serial,
    /// In a browser: the error scopes `Held::checked` popped, whose answers are still to come
    /// (`Gpu::settle` awaits them).
    #[cfg(target_arch = "wasm32")]
    unsettled: Mutex<Vec<crate::browser::Unsettled>>,
}

impl Serialised {
    /// `serialise`: the device is on wgpu's GL backend.
    pub(crate) fn new(device: wgpu::Device, queue: wgpu::Queue, serialise: bool) -> Serialised {
        Serialised {
            device,
            queue,
            serial: Serial::new(serialise),
            #[cfg(target_arch = "wasm32")]
            unsettled: Mutex::new(Vec::new()),
        }
    }

    /// The device and queue, with this device's lock held (GL) until the [`Held`] is dropped.
    pub(crate) fn hold(&self) -> Held<'_> {
        let guard = self.serial.lock();
        Held {
            device: &self.device,
            queue: &self.queue,
            serial: &self.serial,
            #[cfg(target_arch = "wasm32")]
            unsettled: &self.unsettled,
            _guard: guard,
        }
    }

    /// The device's limits (wgpu-core keeps them: no hal call, no lock).
    pub(crate) fn limits(&self) -> wgpu::Limits {
        self.device.limits()
    }
}

/// The device while this thread holds it: every wgpu call goes through one.
#[must_use]
pub(crate) struct Held<'g> {
    device: &'g wgpu::Device,
    queue: &'g wgpu::Queue,
    serial: &'g Serial,
    #[cfg(target_arch = "wasm32")]
    unsettled: &'g Mutex<Vec<crate::browser::Unsettled>>,
    _guard: Option<ReentrantMutexGuard<'g, ()>>,
}

impl<'g> Held<'g> {
    pub(crate) fn device(&self) -> &'g wgpu::Device {
        self.device
    }

    pub(crate) fn queue(&self) -> &'g wgpu::Queue {
        self.queue
    }

    /// The error scopes popped in a browser and not yet settled.
    #[cfg(target_arch = "wasm32")]
    pub(crate) fn unsettled(&self) -> &'g Mutex<Vec<crate::browser::Unsettled>> {
        self.unsettled
    }

    /// Keeps `value` (a wgpu object, or a struct of them) so that its drop is serialised too.
    pub(crate) fn keep<T: Send + Sync + 'static>(&self, value: T) -> OnDevice<T> {
        OnDevice { value: Arc::new(value), serial: self.serial.clone() }
    }

    /// Waits until the device has finished all submitted work. A wait that runs past wgpu's
    /// timeout (GL: about 2 s per try) is tried again: a long draw is not an error.
    pub(crate) fn wait_idle(&self) -> Result<(), wgpu::PollError> {
        loop {
            match self.device.poll(wgpu::PollType::wait_indefinitely()) {
                Err(wgpu::PollError::Timeout) => continue,
                Err(e) => return Err(e),
                Ok(_) => return Ok(()),
            }
        }
    }
}

/// A wgpu object (or a struct of them) kept between calls: shared by its clones, and freed under
/// the device's lock (see the module's notes).
pub(crate) struct OnDevice<T: Send + Sync + 'static> {
    value: Arc<T>,
    serial: Serial,
}

impl<T: Send + Sync + 'static> OnDevice<T> {
    /// Whether two handles share one object.
    pub(crate) fn same(a: &OnDevice<T>, b: &OnDevice<T>) -> bool {
        Arc::ptr_eq(&a.value, &b.value)
    }
}

impl<T: Send + Sync + 'static> Clone for OnDevice<T> {
    fn clone(&self) -> OnDevice<T> {
        OnDevice { value: self.value.clone(), serial: self.serial.clone() }
    }
}

impl<T: Send + Sync + 'static> std::ops::Deref for OnDevice<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.value
    }
}

impl<T: Send + Sync + std::fmt::Debug + 'static> std::fmt::Debug for OnDevice<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.value.fmt(f)
    }
}

impl<T: Send + Sync + 'static> Drop for OnDevice<T> {
    fn drop(&mut self) {
        // The list keeps the object alive past this handle's own reference, which goes when
        // this returns; the object itself is freed by a later `hold`.
        let object: Arc<dyn Any + Send + Sync> = self.value.clone();
        self.serial.release(&object);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Counted(Arc<std::sync::atomic::AtomicUsize>);
    impl Drop for Counted {
        fn drop(&mut self) {
            self.0.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        }
    }

    fn kept(serial: &Serial, freed: &Arc<std::sync::atomic::AtomicUsize>) -> OnDevice<Counted> {
        OnDevice { value: Arc::new(Counted(freed.clone())), serial: serial.clone() }
    }

    #[test]
    fn serialised_objects_are_freed_by_the_next_hold_once_every_handle_is_gone() {
        let freed = Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let serial = Serial::new(true);
        let a = kept(&serial, &freed);
        let b = a.clone();
        drop(a);
        drop(serial.lock());
        assert_eq!(freed.load(std::sync::atomic::Ordering::SeqCst), 0, "a clone still holds it");
        drop(b);
        assert_eq!(freed.load(std::sync::atomic::Ordering::SeqCst), 0, "a drop never frees outside the lock");
        drop(serial.lock());
        assert_eq!(freed.load(std::sync::atomic::Ordering::SeqCst), 1);
        let Some(shared) = &serial.0 else { return };
        assert!(shared.released.lock().is_empty());
    }

    #[test]
    fn unserialised_objects_are_freed_by_their_drop() {
        let freed = Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let serial = Serial::new(false);
        drop(kept(&serial, &freed));
        assert_eq!(freed.load(std::sync::atomic::Ordering::SeqCst), 1);
    }

    #[test]
    fn objects_owning_kept_objects_free_them_in_one_hold() {
        let freed = Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let serial = Serial::new(true);
        let inner = kept(&serial, &freed);
        let outer = OnDevice { value: Arc::new((inner, Counted(freed.clone()))), serial: serial.clone() };
        drop(outer);
        drop(serial.lock());
        assert_eq!(freed.load(std::sync::atomic::Ordering::SeqCst), 2);
    }

    #[test]
    fn a_thread_can_hold_twice() {
        let serial = Serial::new(true);
        let first = serial.lock();
        let second = serial.lock();
        assert!(first.is_some() && second.is_some());
    }
}

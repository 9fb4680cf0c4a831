//! The runtime in a browser (`wasm32`, wgpu's WebGPU backend), for glsl-run-web.
//!
//! Nothing may block there: the browser answers a request for an adapter, a buffer map or an
//! error scope only once the page's code has returned to its event loop. So the device is
//! opened with an `async` [`Gpu::in_browser`], a read-back is awaited
//! (`Target::read_in_browser`, `draw.rs`), and the error scopes `Held::checked` opens around
//! each creation and submission are popped at once (WebGPU's scopes are a stack, so that part is
//! synchronous) while their answers are kept and awaited after the frame by [`Gpu::settle`]. The
//! error a frame ends with is then the same `GpuError` the native runtime returns at once.

use crate::serial::Held;
use crate::{Gpu, GpuError, error_text};
use std::future::Future;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll, Waker};

/// One creation or submission's popped error scopes (out of memory, validation), answers to come.
pub(crate) struct Unsettled {
    what: String,
    memory: Pin<Box<dyn Future<Output = Option<wgpu::Error>> + Send>>,
    validation: Pin<Box<dyn Future<Output = Option<wgpu::Error>> + Send>>,
}

impl Held<'_> {
    /// As the native `checked`, with the scopes' answers kept for [`Gpu::settle`].
    pub(crate) fn checked<T>(&self, what: &str, f: impl FnOnce() -> T) -> Result<T, GpuError> {
        let memory = self.device().push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device().push_error_scope(wgpu::ErrorFilter::Validation);
        let v = f();
        let validation = Box::pin(validation.pop());
        let memory = Box::pin(memory.pop());
        self.unsettled().lock().push(Unsettled { what: what.to_string(), memory, validation });
        Ok(v)
    }
}

impl Gpu {
    /// A device on the browser's WebGPU adapter (`navigator.gpu`).
    pub async fn in_browser() -> Result<Gpu, GpuError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::BROWSER_WEBGPU;
        desc.flags = wgpu::InstanceFlags::empty();
        let instance = wgpu::Instance::new(desc);
        let adapter = instance.request_adapter(&wgpu::RequestAdapterOptions::default()).await.map_err(|e| GpuError::Device {
            adapter: "WebGPU".into(),
            why: format!("this browser gives no WebGPU adapter ({e}); WebGPU needs a recent Chrome, Edge, Safari or Firefox"),
        })?;
        Gpu::open(adapter).await
    }

    /// Waits for the answers of every error scope opened since the last settle, and returns the
    /// first error, as the native runtime would have at the call that caused it.
    pub async fn settle(&self) -> Result<(), GpuError> {
        let pending: Vec<Unsettled> = std::mem::take(&mut *self.device.hold().unsettled().lock());
        let mut first = None;
        for u in pending {
            let invalid = u.validation.await;
            let memory = u.memory.await;
            if first.is_some() {
                continue;
            }
            if memory.is_some() {
                first = Some(GpuError::OutOfMemory { what: u.what });
            } else if let Some(e) = invalid {
                first = Some(GpuError::Rejected { what: u.what, why: error_text(&e) });
            }
        }
        first.map_or(Ok(()), Err)
    }
}

/// What a map callback has said so far, and who to wake when it does.
#[derive(Default)]
struct MapState {
    result: Option<Result<(), String>>,
    waker: Option<Waker>,
}

/// The future of a whole buffer mapped for reading.
struct Mapped(Arc<parking_lot::Mutex<MapState>>);

impl Future for Mapped {
    type Output = Result<(), String>;
    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let mut state = self.0.lock();
        match state.result.take() {
            Some(r) => Poll::Ready(r),
            None => {
                state.waker = Some(cx.waker().clone());
                Poll::Pending
            }
        }
    }
}

/// Maps `buffer` for reading; resolves when the browser has mapped it.
pub(crate) fn mapped(buffer: &wgpu::Buffer) -> impl Future<Output = Result<(), String>> + use<> {
    let state = Arc::new(parking_lot::Mutex::new(MapState::default()));
    let answer = state.clone();
    buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
        let mut s = answer.lock();
        s.result = Some(r.map_err(|e| e.to_string()));
        if let Some(w) = s.waker.take() {
            w.wake();
        }
    });
    Mapped(state)
}

// VtkView's OpenGL plumbing: VTK renders with Qt's context into its own framebuffer, which
// paintGL then blits into the QOpenGLWidget's framebuffer. See docs/TOOLCHAIN ("VTK inside a
// Qt6 widget") for why each step is there.
#include <vtkCommand.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

#include <QOpenGLContext>
#include <cmath>

#include "render/vtk_view.h"
#include "render/vtk_view_impl.h"

namespace agrimap::render {

void VtkView::initializeGL() {
  vtkGenericOpenGLRenderWindow* w = d_->window;
  w->SetOwnContext(false);         // Qt created the context and owns it
  w->SetFrameBlitModeToNoBlit();   // we blit in paintGL, into Qt's framebuffer
  w->SetReadyForRendering(false);  // only inside paintGL is a framebuffer of ours bound
  w->SetMultiSamples(0);           // VTK's default 8x MSAA halves llvmpipe's frame rate
  w->SetIsDirect(true);
  w->SetSupportsOpenGL(true);
  w->SetMapped(true);
  w->RemoveAllObservers();
  // VTK asks for the context before it draws. Making it current again when it already is
  // would rebind Qt's framebuffer under VTK ("FBO incomplete", black frames).
  w->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkView::on_make_current);
  w->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkView::on_is_current);
  w->OpenGLInitContext();
  d_->interactor->Initialize();
  d_->gl_ready = true;
  d_->decor->enable_axes();
  // A reparented widget gets a new context: free VTK's resources with the old one.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkView::release_graphics,
          Qt::UniqueConnection);
}

void VtkView::on_make_current(vtkObject*, unsigned long, void*) {
  if (QOpenGLContext::currentContext() != context()) makeCurrent();
}

void VtkView::on_is_current(vtkObject*, unsigned long, void* call_data) {
  *static_cast<bool*>(call_data) = QOpenGLContext::currentContext() == context();
}

void VtkView::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  const int wp = static_cast<int>(std::lround(w * dpr));
  const int hp = static_cast<int>(std::lround(h * dpr));
  d_->window->SetSize(wp, hp);
  d_->interactor->UpdateSize(wp, hp);
  d_->window->SetDPI(static_cast<int>(std::lround(72 * dpr)));  // text at the same size
  d_->point_px = static_cast<float>(2.0 * dpr);
  for (auto& [id, layer] : d_->layers) layer->set_point_size(d_->point_px);
}

void VtkView::paintGL() {
  frame_clock_.start();
  frame_pending_ = true;
  vtkGenericOpenGLRenderWindow* w = d_->window;
  vtkOpenGLState* state = w->GetState();
  // Qt changed GL state behind VTK's cache: re-read it, and save it for Qt.
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK's shaders expect GL_LEQUAL
  w->SetReadyForRendering(true);
  w->Render();
  w->SetReadyForRendering(false);

  // Copy VTK's resolved image into Qt's framebuffer.
  const int* size = w->GetSize();
  const int wp = size[0], hp = size[1];
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  unsigned int draw_buffer = GL_COLOR_ATTACHMENT0;
  state->vtkglDrawBuffers(1, &draw_buffer);
  w->GetDisplayFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
  w->GetDisplayFramebuffer()->ActivateReadBuffer(0);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglViewport(0, 0, wp, hp);
  state->vtkglBlitFramebuffer(0, 0, wp, hp, 0, 0, wp, hp, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // Qt composes the widget with alpha: VTK clears to an opaque background (see the
  // constructor) and blends with dst alpha = 1, so no pixel shows the window behind it
  // (a full-frame alpha clear here cost ~10 % of an interactive frame on llvmpipe).
  state->Pop();

  std::size_t drawn = 0;
  for (const auto& [id, layer] : d_->layers) drawn += layer->drawn_points();
  drawn_points_ = drawn;
  last_frame_full_ = drawn == total_points();
  frame_interactive_ = interacting_ && !last_frame_full_;
}

void VtkView::release_graphics() {
  if (!d_->gl_ready) return;
  d_->gl_ready = false;
  makeCurrent();
  d_->window->Finalize();  // frees VBOs, shaders and VTK's framebuffers in this context
  doneCurrent();
}

}  // namespace agrimap::render

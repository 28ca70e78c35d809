// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqAccentPencilBehavior
 * @brief   The plugin's part of the ParaView GUI: display, macros, Abort.
 *
 * Display. ParaView shows a new image coloured through Cool to Warm with a colour legend, in a
 * 3D perspective camera. For the proxies whose XML carries the hint
 * `<AccentPencilDisplay colors="grey|direct"/>` (the drawing and its grey stages, LIC,
 * the photograph reader) this behaviour, once per new representation and after ParaView's
 * own Apply handling, hides the legend, shows photographs in their own colours
 * (colors="direct": Map Scalars off) and, when the image is alone in a render view,
 * switches the view to 2D interaction (parallel projection) and fits the camera to it.
 * The grey colour map itself comes from AccentPencilDisplaySettings, so it also holds
 * in pvpython and pvbatch.
 *
 * Macros. At startup it puts the plugin's macros ("Photo to Pencil Drawing", "Flow LIC
 * of the Vortex Street") in the Macros menu.
 *
 * Abort. ParaView 5.11 neither enables its Abort button nor lets it be clicked during a
 * run (no events are processed while a filter executes), and its abort signal reaches no
 * filter. For runs started with Apply, while one of the plugin's filters reports
 * progress, this behaviour does what later ParaView versions do: it enables the button,
 * disables the rest of the main window (all but its status bar), drops key presses and
 * shortcuts, and processes events at the progress reports (at most every 0.1 s). On
 * Abort it sets AbortExecute on the plugin's running filters, which stop inside their
 * loops and leave an output without arrays. Once the run has ended, an aborted filter
 * is marked modified (Apply lights up), so one click draws it again. Builtin sessions
 * only: with a separate server the algorithms are not in this process.
 */
#ifndef pqAccentPencilBehavior_h
#define pqAccentPencilBehavior_h

#include <QElapsedTimer>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QWidget>

class pqPipelineSource;
class pqRepresentation;

class pqAccentPencilBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqAccentPencilBehavior(QObject* parent = nullptr);
  ~pqAccentPencilBehavior() override;

  void startup();
  void shutdown();

  /// While events are processed during a run: no key presses or shortcuts get through.
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* representation);
  void onProgress(const QString& message, int progress);
  void onProgressEnd();
  void onAbort();

private:
  /// Light Apply up for an aborted filter; clicking it runs the filter again.
  void RunAgainOnApply(pqPipelineSource* source);

  bool AbortEnabled = false;         ///< we enabled ParaView's Abort button for this run
  QList<QPointer<QWidget>> Disabled; ///< what we disabled in the main window meanwhile
  QList<QPointer<QObject>> Aborted;  ///< the pqPipelineSources aborted in this run
  bool InEvents = false;             ///< inside our processEvents (progress can re-enter)
  bool InApply = false;              ///< the run was started by the Apply button
  QElapsedTimer SinceEvents;
  Q_DISABLE_COPY(pqAccentPencilBehavior)
};

#endif

// A drag of the mouse at display rate: one pointer move per animation frame, dispatched inside
// the page (a CDP round trip per move would space the frames far apart), from x0 to x1 and
// back along y, over `steps` frames. Used for the per-frame CPU budgets.
export async function dragAtDisplayRate(page, { x0, x1, y, steps }) {
  await page.evaluate(({ x0, x1, y, steps }) => new Promise((resolve) => {
      const canvas = document.getElementById('fluxgate_canvas');
      const opts = (x) => ({ clientX: x, clientY: y, button: 0, buttons: 1, bubbles: true, pointerType: 'mouse', isPrimary: true, pointerId: 1 });
      canvas.dispatchEvent(new PointerEvent('pointerdown', opts(x0)));
      let i = 0;
      const tick = () => {
        i += 1;
        const t = i / steps;
        const x = x0 + (x1 - x0) * (t < 0.5 ? 2 * t : 2 - 2 * t);
        document.dispatchEvent(new MouseEvent('mousemove', opts(x)));
        if (i < steps) {
          requestAnimationFrame(tick);
        } else {
          document.dispatchEvent(new PointerEvent('pointerup', { ...opts(x), buttons: 0 }));
          resolve();
        }
      };
      requestAnimationFrame(tick);
    }), { x0, x1, y, steps });
}

//! Fluxgate Lab's entry point: a native window, or (on wasm32) the app on the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    env_logger::init();
    let serial = match fluxgate_lab::live::device::from_args(std::env::args().skip(1)) {
        Ok(serial) => serial,
        Err(why) if why.is_empty() => {
            println!("{}", fluxgate_lab::live::device::USAGE);
            return Ok(());
        }
        Err(why) => {
            eprintln!("fluxgate-lab: {why}\n{}", fluxgate_lab::live::device::USAGE);
            std::process::exit(2);
        }
    };
    let options = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("Fluxgate Lab")
            .with_inner_size([1440.0, 880.0]),
        ..Default::default()
    };
    eframe::run_native(
        "Fluxgate Lab",
        options,
        Box::new(|cc| {
            let mut app = fluxgate_lab::FluxgateLab::new(cc);
            app.remember = true;
            app.system_lang = ["LC_ALL", "LC_MESSAGES", "LANG"]
                .into_iter()
                .find_map(|key| std::env::var(key).ok().filter(|v| !v.is_empty()))
                .map_or(fluxgate_lab::i18n::Lang::En, |tag| {
                    fluxgate_lab::i18n::Lang::from_locale(&tag)
                });
            if let Some(stored) = fluxgate_lab::persist::load() {
                app.restore(&stored);
            }
            // The live source starts on the named device, as *Connect a sensor…* would.
            if let Some((device, baud)) = serial {
                fluxgate_lab::live::device::choose(device);
                app.apply_query(&format!("live=serial&live_baud={baud}"));
            }
            Ok(Box::new(app))
        }),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    fluxgate_lab::web::start();
}

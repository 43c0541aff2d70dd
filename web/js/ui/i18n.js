// ui/i18n.js: the page's own words in Italian and English (the parameters' labels are in
// data/params.json). The lecture's terms: ambiente, riflessione diffusa, riflessione speculare, emissione.
// A word with {names} in it is a template: say(lang, key, {name: value}) fills it in.
export const STRINGS = {
  it: {
    title: "Esploratore dell'illuminazione", subtitle: "modello di illuminazione locale",
    view: "Vista", single: "singola", split: "divisa", terms: "un pannello per termine", shininess: "sequenza di lucentezza",
    compare: "Confronto", vertexFragment: "per vertice | per fragment", phongBlinn: "Phong | Blinn-Phong", frozen: "prima | dopo (destra bloccata)",
    flatVertex: "piatta | per vertice", flatFragment: "piatta | per fragment", meshFile: "file della mesh", builtInShapes: "forme predefinite",
    openMesh: "apri mesh", meshLoading: "lettura di {name}: {phase} {percent}%", meshLoaded: "{name}: {triangles} triangoli",
    meshMissing: "{name}: la scena nomina il file della mesh {file}, che non è stato scelto; scegli la scena e la mesh insieme (o apri prima la mesh); la scena attuale resta",
    meshLocal: "mesh da un file locale: un link non può portarla con sé",
    flatNote: "Ombreggiatura flat: un colore per triangolo, calcolato al suo baricentro con la sua normale geometrica; i valori qui sotto sono quelli del baricentro",
    freeze: "blocca la destra", resolution: "Risoluzione", fit: "adatta alla finestra", sceneSize: "dimensione della scena",
    resetCamera: "reimposta la camera", saveImage: "salva immagine", exportScene: "esporta scena", importScene: "importa scena",
    copyLink: "copia il link", fullscreen: "schermo intero", largeText: "testo grande", help: "aiuto", language: "Lingua",
    addLight: "aggiungi luce", removeLight: "rimuovi", light: "Luce", none: "—", intensity: "intensità", colour: "colore",
    frameGpu: "misurato dalla GPU", frameSync: "tempo reale sincronizzato", frameWaiting: "misura in corso", fps: "fotogrammi/s",
    frame: "tempo per fotogramma", probeHint: "Clicca sull'oggetto per vedere N, L, V, R, H e l'equazione in quel pixel.",
    probeTitle: "Il pixel", equation: "Equazione", atPixel: "in questo pixel", sum: "somma", clamped: "limitato a [0, 1]",
    eightBit: "8 bit", ambientT: "ambiente", diffuseT: "riflessione diffusa", specularT: "riflessione speculare", emissionT: "emissione",
    globalAmbientT: "ambiente globale", plots: "Grafici", attenuationPlot: "attenuazione in funzione della distanza",
    spotPlot: "fattore dello spot in funzione dell'angolo", lobePlot: "lobo speculare cosⁿ", distance: "distanza d", angle: "angolo",
    tennis: "Le palline da tennis (legge del coseno di Lambert)", rays: "raggi", tilt: "inclinazione", received: "ricevute",
    shortcuts: "Scorciatoie da tastiera", close: "chiudi", vertexNote: "Ombreggiatura per vertice: il pixel mostra l'interpolazione dei colori dei vertici",
    noWebGL2: "Questo browser non offre WebGL2, necessario all'esploratore.", contextLost: "Contesto WebGL perso: ripristino in corso…",
    contextRestored: "Contesto WebGL ripristinato.", linkCopied: "Link copiato.", highpMissing: "Questo dispositivo non ha precisione highp nel fragment shader: i valori possono essere imprecisi.",
    noSurface: "Nessuna superficie in quel pixel.",
    pitfall: "Trappola", pitfallNone: "nessuna", speedTitle: "Velocità e accuratezza", measure: "misura qui", auto: "scegli da solo",
    speedNote: "Misura, su questo dispositivo, ogni metodo a vari dettagli contro il calcolo per fragment al dettaglio più fine; «scegli da solo» prende il più economico che tiene ogni pixel entro 1/255.",
    benchCharts: "grafici: velocità e accuratezza misurate in anticipo su una macchina di riferimento", chosen: "scelto", measuring: "misurazione…",
    error: "Errore: {message}",
    urlNotAllowed: "URL: {key}={value} non è ammesso; ammessi: {allowed}",
    urlOutOfRange: "URL: {key}={value} è fuori intervallo; ammesso: un numero in [{lo}, {hi}]",
    urlNoSuchLight: "URL: {key}={value} non è una luce della scena",
    sceneHttp: "{name}: impossibile caricare il file della scena (HTTP {status})",
    meshFetch: "{name}: impossibile caricare il file della mesh ({status})",
    meshNotLoaded: "{name}: la scena nomina il file della mesh {file}, che il link non porta con sé; si mostra la scena predefinita",
    meshDefault: "si mostra la scena predefinita",
    speedDetail: "dettaglio", speedMs: "{method}: ms", speedError: "{method}: errore massimo",
    benchMachine: "{renderer}, {cpus} CPU{quick}: {studies}. L'ombreggiatura per vertice smette di convenire a: {crossovers}.",
    benchQuick: " (esecuzione rapida)", benchNever: "mai, fino alla mesh più fine", benchTriangles: "{n} triangoli",
    verdictNone: "nessuna misura tiene ogni pixel entro 1/255", verdictBest: "{method} al dettaglio {detail}: {ms} ms",
    verdictCheapest: " (il metodo più semplice tra quelli veloci quanto {method} al dettaglio {detail}, {ms} ms)",
    verdictRival: "; {method} richiederebbe il dettaglio {detail}: {ms} ms", verdictNoRival: "; {method}: nessun dettaglio misurato basta",
    "study:diffuse-sphere": "sfera diffusa", "study:narrow-spot-plane": "piano sotto uno spot stretto", "study:shiny-sphere": "sfera lucida",
    "study:teapot": "teiera", "study:diffuse-cube": "cubo diffuso", "short:flat": "piatta", "short:vertex": "per vertice", "short:fragment": "per fragment", "study:scaling": "costo in funzione dei triangoli", unitDeg: "°", unitPx: "px",
    clampedTo: "{typed} è fuori intervallo: usato {used} (ammesso: da {lo} a {hi})", unusedBy: "non usati da una luce",
    lessonStart: "lezione", lessonPrev: "◀ indietro", lessonNext: "avanti ▶", lessonExit: "esci dalla lezione",
    statusLine: "{shape}, ombreggiatura {shading}, {model}; luci: {lights}", noLights: "nessuna",
    lessonCount: "passo {n} di {count}", lessonControls: "In questo passo", lessonMissing: "Lezione non disponibile ({reason})",
    controlsButton: "controlli", splitLayout: "disposizione", splitSide: "affiancate", splitWipe: "a tendina",
    before: "prima (bloccata)", after: "dopo (ora)", drawingSize: "disegno: {w}×{h} pixel ({how}); immagine del file della scena: {sw}×{sh}",
    legendLecture: "min(1/(c₁+c₂d+c₃d²), 1)", legendPhysical: "1/d² (fisica)",
    showHandles: "maniglie delle luci", keyHandles: "mostra / nascondi le maniglie delle luci",
    viewLabel: "la scena disegnata: trascina per ruotare, clic per sondare un pixel, Ctrl+rotella o pizzico per lo zoom",
    // -- view visuals (wireframe, probe diagram, image with labels)
    showWire: "spigoli dei triangoli", saveOverlays: "con frecce ed etichette",
    exportDiagram: "scarica il diagramma", diagramLabel: "N, L, R, V, H nel piano di N e L nel pixel sondato, con gli angoli θ e α",
    diagramCaption: "Nel piano di N e L (luce {light}); la linea è la superficie.", diagramProjected: "{names} proiettati nel piano (fuori di {angles}).",
    diagramProjectedOne: "{names} proiettato nel piano (fuori di {angles}).", diagramTheta: "θ: tra N e L", diagramAlphaPhong: "α: tra R e V",
    diagramAlphaBlinn: "α: tra N e H", diagramSurface: "superficie", diagramAnd: " e ",
    // -- interaction: undo / redo, animation, reset scene
    undo: "annulla", redo: "ripeti", resetScene: "reimposta la scena",
    play: "anima", turnWhat: "fa girare", turnLight: "la luce", turnObject: "l'oggetto", turnSpeed: "velocità",
    // -- pitfalls, measure progress, wording
    pitfallCompare: "trappola | corretto", pitfallSide: "con la trappola", correctSide: "corretto",
    pitfallMeasuring: "misura della differenza…",
    pitfallChanges: "su questo dispositivo la trappola cambia il {share} % dei pixel, fino a {max}/255",
    pitfallNoChange: "su questo dispositivo questa trappola non cambia nessun pixel (differenza massima 0/255): la GPU fa già ciò che fa la protezione",
    pitfallNotInCompare: "in questo confronto nessuna delle due metà disegna la trappola: scegli «trappola | corretto» per vederla accanto all'immagine corretta",
    pitfallEveryPanel: "la trappola è disegnata in tutta la vista; la vista divisa «trappola | corretto» la mette accanto all'immagine corretta e la misura",
    pitfallBack: "«nessuna» riporta la scena e la vista di prima",
    measureStep: "misura {done} di {total}", measureCancel: "annulla",
    measureCancelled: "misura annullata: nessun risultato applicato", meshBuilding: "costruzione della mesh…",
    frameIdle: "fermo", lectureStar: "★ = materiale della tabella della lezione",
    // -- class fixes: the plots' light, the terms switched off
    plotLight: "luce dei grafici", termsOff: "spenti: {terms}",
    // -- a lecturer's walkthrough: the names screen readers give the bar and the controls
    pageTools: "strumenti della pagina", controlsPanel: "comandi", lessonResume: "riprendi la lezione (passo {n})",
    // -- shader source
    shaderButton: "shader", shaderTitle: "Lo shader che disegna la vista", shaderVertex: "vertex shader",
    shaderFragment: "fragment shader",
    shaderNote: "Il sorgente come lo riceve la GPU: i file di web/shaders/ con gli #include espansi, poi le #define del contratto e quelle della scena (solo i termini accesi, il modello speculare, ADD_EACH_LIGHT: una chiamata di lightColour per luce). I numeri di riga sono quelli dei messaggi del compilatore.",
    // -- keys (ui/keys.js)
    keyAnyKey: "un tasto qualsiasi", keyUnblack: "a schermo nero: riporta la pagina (anche un clic)",
    keyAmbient: "ambiente sì/no", keyDiffuse: "riflessione diffusa sì/no", keySpecular: "riflessione speculare sì/no",
    keyEmission: "emissione sì/no", keyShading: "per fragment / per vertice / piatta", keySpecularModel: "Phong / Blinn-Phong",
    keyMesh: "oggetto successivo", keyViewSingle: "vista singola", keyViewSplit: "vista divisa",
    keyViewTerms: "un pannello per termine", keyViewShininess: "sequenza di lucentezza", keyResetCamera: "reimposta la camera",
    keyFullscreen: "schermo intero", keyLarge: "testo grande", keyLanguage: "italiano / English", keyHelp: "questo aiuto",
    keyCloseDrawer: "nei controlli: chiudili (anche in una casella)", keyCloseShader: "nel sorgente dello shader: chiudilo",
    keyEscape: "chiudi l'aiuto / la sonda / i controlli; annulla la misura in corso",
    keyDrawer: "apri / chiudi i controlli", keyHandles: "mostra / nascondi le maniglie delle luci",
    keyWire: "mostra / nascondi gli spigoli dei triangoli", keyUndo: "annulla", keyRedo: "ripeti",
    keyAnimate: "anima / ferma la luce o l'oggetto", keyBlackout: "schermo nero (un tasto qualsiasi o un clic lo toglie)",
    keyClicker: "passo successivo / precedente della lezione; fuori dalla lezione: torna al passo lasciato",
    keyArrows: "passo successivo / precedente della lezione (non in un cursore o in un menu)",
    keyClickLabel: "clic sull'oggetto", keyClickProbe: "sonda il pixel",
  },
  en: {
    title: "Lighting Explorer", subtitle: "the local lighting model",
    view: "View", single: "single", split: "split", terms: "one panel per term", shininess: "shininess sequence",
    compare: "Compare", vertexFragment: "vertex | fragment", phongBlinn: "Phong | Blinn-Phong", frozen: "before | after (right frozen)",
    flatVertex: "flat | vertex", flatFragment: "flat | fragment", meshFile: "mesh file", builtInShapes: "built-in shapes",
    openMesh: "open mesh", meshLoading: "reading {name}: {phase} {percent}%", meshLoaded: "{name}: {triangles} triangles",
    meshMissing: "{name}: the scene names the mesh file {file}, which was not chosen; choose the scene and the mesh together (or open the mesh first); the current scene stays",
    meshLocal: "mesh from a local file: a link cannot carry it",
    flatNote: "Flat shading: one colour per triangle, computed at its centroid with its geometric normal; the values below are the centroid's",
    freeze: "freeze the right side", resolution: "Resolution", fit: "fit the window", sceneSize: "scene size",
    resetCamera: "reset camera", saveImage: "save image", exportScene: "export scene", importScene: "import scene",
    copyLink: "copy link", fullscreen: "full screen", largeText: "large text", help: "help", language: "Language",
    addLight: "add light", removeLight: "remove", light: "Light", none: "—", intensity: "intensity", colour: "colour",
    frameGpu: "GPU timer", frameSync: "synchronised wall time", frameWaiting: "measuring", fps: "fps",
    frame: "frame time", probeHint: "Click the object to see N, L, V, R, H and the equation at that pixel.",
    probeTitle: "The pixel", equation: "Equation", atPixel: "at this pixel", sum: "sum", clamped: "clamped to [0, 1]",
    eightBit: "8 bits", ambientT: "ambient", diffuseT: "diffuse reflection", specularT: "specular reflection", emissionT: "emission",
    globalAmbientT: "global ambient", plots: "Plots", attenuationPlot: "attenuation against distance",
    spotPlot: "spot factor against angle", lobePlot: "specular lobe cosⁿ", distance: "distance d", angle: "angle",
    tennis: "The tennis balls (Lambert's cosine law)", rays: "rays", tilt: "tilt", received: "received",
    shortcuts: "Keyboard shortcuts", close: "close", vertexNote: "Vertex shading: the pixel shows the interpolated vertex colours",
    noWebGL2: "This browser offers no WebGL2, which the Lighting Explorer needs.", contextLost: "WebGL context lost: restoring…",
    contextRestored: "WebGL context restored.", linkCopied: "Link copied.", highpMissing: "This device has no highp precision in fragment shaders: values may be inaccurate.",
    noSurface: "No surface at that pixel.",
    pitfall: "Pitfall", pitfallNone: "none", speedTitle: "Speed vs accuracy", measure: "measure here", auto: "auto",
    speedNote: "Times every method at several details on this device against fragment shading on the finest mesh; auto picks the cheapest that keeps every pixel within 1/255.",
    benchCharts: "charts: speed and accuracy measured beforehand on a reference computer", chosen: "chosen", measuring: "measuring…",
    error: "Error: {message}",
    urlNotAllowed: "URL: {key}={value} is not allowed; allowed: {allowed}",
    urlOutOfRange: "URL: {key}={value} is out of range; allowed: a number in [{lo}, {hi}]",
    urlNoSuchLight: "URL: {key}={value} is not a light of the scene",
    sceneHttp: "{name}: cannot load the scene file (HTTP {status})",
    meshFetch: "{name}: cannot load the mesh file ({status})",
    meshNotLoaded: "{name}: the scene names the mesh file {file}, which the link does not carry; the default scene is shown",
    meshDefault: "the default scene is shown",
    speedDetail: "detail", speedMs: "{method} ms", speedError: "{method} max error",
    benchMachine: "{renderer}, {cpus} CPUs{quick}: {studies}. Vertex shading stops paying at: {crossovers}.",
    benchQuick: " (quick run)", benchNever: "never, up to the finest mesh", benchTriangles: "{n} triangles",
    controlsButton: "controls", splitLayout: "layout", splitSide: "side by side", splitWipe: "wipe",
    before: "before (frozen)", after: "after (now)", drawingSize: "drawing: {w}×{h} pixels ({how}); the scene file's image: {sw}×{sh}",
    legendLecture: "min(1/(c₁+c₂d+c₃d²), 1)", legendPhysical: "1/d² (physics)",
    showHandles: "light handles", keyHandles: "show / hide the light handles",
    viewLabel: "the rendered scene: drag to orbit, click to probe a pixel, Ctrl+wheel or pinch to zoom",
    verdictNone: "nothing measured keeps every pixel within 1/255", verdictBest: "{method} at detail {detail}: {ms} ms",
    verdictCheapest: " (the least model among those as fast as {method} at detail {detail}, {ms} ms)",
    verdictRival: "; {method} would need detail {detail}: {ms} ms", verdictNoRival: "; {method}: no measured detail meets it",
    "study:diffuse-sphere": "diffuse sphere", "study:narrow-spot-plane": "plane under a narrow spot", "study:shiny-sphere": "shiny sphere",
    "study:teapot": "teapot", "study:diffuse-cube": "diffuse cube", "short:flat": "flat", "short:vertex": "vertex", "short:fragment": "fragment", "study:scaling": "cost against triangles", unitDeg: "°", unitPx: "px",
    clampedTo: "{typed} is out of range: {used} is used (allowed: {lo} to {hi})", unusedBy: "not used by a light of type",
    lessonStart: "lesson", lessonPrev: "◀ previous", lessonNext: "next ▶", lessonExit: "leave the lesson",
    statusLine: "{shape}, shading {shading}, {model}; lights: {lights}", noLights: "none",
    lessonCount: "step {n} of {count}", lessonControls: "In this step", lessonMissing: "Lesson not available ({reason})",
    // -- view visuals (wireframe, probe diagram, image with labels)
    showWire: "triangle edges", saveOverlays: "with arrows and labels",
    exportDiagram: "download the diagram", diagramLabel: "N, L, R, V, H in the plane of N and L at the probed pixel, with the angles θ and α",
    diagramCaption: "In the plane of N and L (light {light}); the line is the surface.", diagramProjected: "{names} projected into the plane (out of it by {angles}).",
    diagramProjectedOne: "{names} projected into the plane (out of it by {angles}).", diagramTheta: "θ: between N and L", diagramAlphaPhong: "α: between R and V",
    diagramAlphaBlinn: "α: between N and H", diagramSurface: "surface", diagramAnd: " and ",
    // -- interaction: undo / redo, animation, reset scene
    undo: "undo", redo: "redo", resetScene: "reset scene",
    play: "animate", turnWhat: "turn", turnLight: "the light", turnObject: "the object", turnSpeed: "speed",
    // -- pitfalls, measure progress, wording
    pitfallCompare: "pitfall | correct", pitfallSide: "with the pitfall", correctSide: "correct",
    pitfallMeasuring: "measuring the difference…",
    pitfallChanges: "on this device the pitfall changes {share} % of pixels, by up to {max}/255",
    pitfallNoChange: "on this device this pitfall changes no pixel (max difference 0/255): the GPU already does what the guard does",
    pitfallNotInCompare: "in this comparison neither half draws the pitfall: choose «pitfall | correct» to see it beside the correct picture",
    pitfallEveryPanel: "the pitfall is drawn in the whole view; the split view «pitfall | correct» puts it beside the correct picture and measures it",
    pitfallBack: "«none» brings back the scene and view of before",
    measureStep: "measuring {done} of {total}", measureCancel: "cancel",
    measureCancelled: "measurement cancelled: no result applied", meshBuilding: "building the mesh…",
    frameIdle: "idle", lectureStar: "★ = a material of the lecture's table",
    // -- class fixes: the plots' light, the terms switched off
    plotLight: "the plots' light", termsOff: "off: {terms}",
    // -- a lecturer's walkthrough: the names screen readers give the bar and the controls
    pageTools: "page tools", controlsPanel: "controls", lessonResume: "back to the lesson (step {n})",
    // -- shader source
    shaderButton: "shader", shaderTitle: "The shader that draws the view", shaderVertex: "vertex shader",
    shaderFragment: "fragment shader",
    shaderNote: "The source as the GPU receives it: web/shaders/'s files with the #includes expanded, then the contract's #defines and the scene's own (only the terms switched on, the specular model, ADD_EACH_LIGHT: one call of lightColour per light). The line numbers are those of the compiler's messages.",
    // -- keys (ui/keys.js)
    keyAnyKey: "any key", keyUnblack: "the screen black: brings the page back (a click too)",
    keyAmbient: "ambient on/off", keyDiffuse: "diffuse on/off", keySpecular: "specular on/off",
    keyEmission: "emission on/off", keyShading: "fragment / vertex / flat shading", keySpecularModel: "Phong / Blinn-Phong",
    keyMesh: "next mesh", keyViewSingle: "single view", keyViewSplit: "split view",
    keyViewTerms: "one panel per term", keyViewShininess: "shininess sequence", keyResetCamera: "reset camera",
    keyFullscreen: "full screen", keyLarge: "large text", keyLanguage: "italiano / English", keyHelp: "this help",
    keyCloseDrawer: "in the controls: close them (in a box too)", keyCloseShader: "in the shader's source: close it",
    keyEscape: "close help / the probe / the controls; cancel the measurement under way",
    keyDrawer: "open / close the controls", keyHandles: "show / hide the light handles",
    keyWire: "show / hide the triangle edges", keyUndo: "undo", keyRedo: "redo",
    keyAnimate: "animate / pause the light or the object", keyBlackout: "black screen (any key or a click brings the page back)",
    keyClicker: "next / previous lesson step; outside the lesson: back to the step it was left at",
    keyArrows: "next / previous lesson step (not in a slider or a menu)",
    keyClickLabel: "click the object", keyClickProbe: "probe the pixel",
  },
};

export const LANGUAGES = Object.keys(STRINGS);

// The page's words for `key` in `lang`, with each {name} replaced by args[name].
export function say(lang, key, args = {}) {
  const text = (STRINGS[lang] || STRINGS.en)[key] ?? STRINGS.en[key] ?? key;
  return text.replace(/\{(\w+)\}/g, (whole, name) => (name in args ? String(args[name]) : whole));
}

// The words of the scene's enumerated values (the values themselves are the scene file's and the
// contract's), with the lecture's words: luci direzionali, posizionali, spot (faretti). A value with
// no entry here is shown as it is (a shape's words are contract.shapes[*].label).
export const VALUE_WORDS = {
  type: { directional: { it: "direzionale", en: "directional" }, point: { it: "posizionale", en: "positional (point)" },
    spot: { it: "spot (faretto)", en: "spot" } },
  shading: { fragment: { it: "per fragment", en: "per fragment" }, vertex: { it: "per vertice (Gouraud)", en: "per vertex (Gouraud)" },
    flat: { it: "piatta (una volta per triangolo)", en: "flat (once per triangle)" } },
  specular_model: { phong: { it: "Phong", en: "Phong" }, "blinn-phong": { it: "Blinn-Phong", en: "Blinn-Phong" } },
};

// The materials of data/materials.tsv in Italian (their English names are the file's).
export const MATERIAL_NAMES = {
  it: { Emerald: "smeraldo", Jade: "giada", Obsidian: "ossidiana", Pearl: "perla", Ruby: "rubino", Turquoise: "turchese",
    Brass: "ottone", Bronze: "bronzo", Chrome: "cromo", Copper: "rame", Gold: "oro", Silver: "argento",
    "Polished Bronze": "bronzo lucido", "Polished Copper": "rame lucido", "Polished Gold": "oro lucido",
    "Polished Silver": "argento lucido", Pewter: "peltro", "Black Plastic": "plastica nera", "Black Rubber": "gomma nera" },
};

// The words for value `value` of the field `key` (a scene field's key: "type", "shape", "preset", ...).
export function valueWords(lang, key, value, contract) {
  if (key === "shape" && contract.shapes[value] && contract.shapes[value].label) return contract.shapes[value].label[lang];
  if (key === "preset") return (MATERIAL_NAMES[lang] || {})[value] || value;
  const w = (VALUE_WORDS[key] || {})[value];
  return w ? w[lang] : value;
}

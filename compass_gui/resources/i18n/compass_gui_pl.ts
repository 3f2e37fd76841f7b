<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pl_PL">
    <context>
        <name>AccuracyView</name>
        <message>
            <source>Check by &amp;Monte Carlo</source>
            <translation>Sprawdź metodą &amp;Monte Carlo</translation>
        </message>
        <message>
            <source>Expected error of the deviation observed, in degrees</source>
            <translation>Oczekiwany błąd obserwowanej dewiacji, w stopniach</translation>
        </message>
        <message>
            <source>Expected error of a deflector reading aboard, in per cent</source>
            <translation>Oczekiwany błąd odczytu deflektora na statku, w procentach</translation>
        </message>
        <message>
            <source>Expected error of the deflector reading ashore, in per cent</source>
            <translation>Oczekiwany błąd odczytu deflektora na lądzie, w procentach</translation>
        </message>
        <message>
            <source>How well λ is known, in per cent</source>
            <translation>Z jaką dokładnością znany jest λ, w procentach</translation>
        </message>
        <message>
            <source>&lt;b&gt;Your instruments&lt;/b&gt; — expected errors:</source>
            <translation>&lt;b&gt;Twoje przyrządy&lt;/b&gt; — oczekiwane błędy:</translation>
        </message>
        <message>
            <source>Deviation &amp;observed:</source>
            <translation>&amp;Dewiacja obserwowana:</translation>
        </message>
        <message>
            <source>Deflector a&amp;board:</source>
            <translation>Deflektor na &amp;statku:</translation>
        </message>
        <message>
            <source>Deflector a&amp;shore:</source>
            <translation>Deflektor na &amp;lądzie:</translation>
        </message>
        <message>
            <source>λ &amp;known to:</source>
            <translation>λ z&amp;nany z dokładnością:</translation>
        </message>
        <message>
            <source>T&amp;rials per heading:</source>
            <translation>Liczba &amp;prób na kurs:</translation>
        </message>
        <message>
            <source>&amp;Print the plot…</source>
            <translation>Dr&amp;ukuj wykres…</translation>
        </message>
        <message>
            <source>Save the plot as P&amp;DF…</source>
            <translation>Zapisz wykres jako PD&amp;F…</translation>
        </message>
        <message>
            <source>The Monte Carlo check failed: {message}</source>
            <translation>Sprawdzenie metodą Monte Carlo nie powiodło się: {message}</translation>
        </message>
        <message>
            <source>Monte Carlo check of the expected errors of B and C</source>
            <translation>Sprawdzenie oczekiwanych błędów B i C metodą Monte Carlo</translation>
        </message>
        <message>
            <source>Expected error of B: {b_low:.2f}° to {b_high:.2f}°, of C: {c_low:.2f}° to {c_high:.2f}°, depending on the heading.</source>
            <translation>Oczekiwany błąd B: od {b_low:.2f}° do {b_high:.2f}°, C: od {c_low:.2f}° do {c_high:.2f}°, zależnie od kursu.</translation>
        </message>
        <message>
            <source>Combined expected error of B and C: {value:.2f}°.</source>
            <translation>Łączny oczekiwany błąd B i C: {value:.2f}°.</translation>
        </message>
        <message>
            <source>Best heading for an update with these instruments: {best}; worst: {worst} (the dashed lines).</source>
            <translation>Najlepszy kurs do aktualizacji z tymi przyrządami: {best}; najgorszy: {worst} (linie przerywane).</translation>
        </message>
        <message>
            <source>The Monte Carlo check agrees within {gap:.3f}°.</source>
            <translation>Sprawdzenie metodą Monte Carlo zgadza się z dokładnością do {gap:.3f}°.</translation>
        </message>
        <message>
            <source>Compass heading of the update</source>
            <translation>Kurs kompasowy aktualizacji</translation>
        </message>
        <message>
            <source>Error of B and C</source>
            <translation>Błąd B i C</translation>
        </message>
        <message>
            <source>expected error of B</source>
            <translation>oczekiwany błąd B</translation>
        </message>
        <message>
            <source>expected error of C</source>
            <translation>oczekiwany błąd C</translation>
        </message>
        <message>
            <source>error of B, simulated</source>
            <translation>błąd B, symulacja</translation>
        </message>
        <message>
            <source>error of C, simulated</source>
            <translation>błąd C, symulacja</translation>
        </message>
    </context>
    <context>
        <name>AutoChecks</name>
        <message>
            <source>waiting for the feed's headings</source>
            <translation>oczekiwanie na kursy z łącza NMEA</translation>
        </message>
        <message>
            <source>no fresh true (HDT/THS) heading from the feed</source>
            <translation>brak aktualnego kursu rzeczywistego (HDT/THS) z łącza NMEA</translation>
        </message>
        <message>
            <source>no fresh magnetic (HDG/HDM) heading from the feed</source>
            <translation>brak aktualnego kursu magnetycznego (HDG/HDM) z łącza NMEA</translation>
        </message>
        <message>
            <source>heading steady for {covered:.0f} s; a check after {window:.0f} s</source>
            <translation>kurs stały od {covered:.0f} s; kontrola po {window:.0f} s</translation>
        </message>
        <message>
            <source>waiting for a steady heading (turning more than {turn:g}° a minute)</source>
            <translation>oczekiwanie na stały kurs (zwrot ponad {turn:g}° na minutę)</translation>
        </message>
        <message>
            <source>heading steady; next check in {minutes:.0f} min</source>
            <translation>kurs stały; następna kontrola za {minutes:.0f} min</translation>
        </message>
        <message>
            <source>no fresh position from the feed: the variation is not known</source>
            <translation>brak aktualnej pozycji z łącza NMEA: deklinacja nieznana</translation>
        </message>
        <message>
            <source>no check: {error}</source>
            <translation>brak kontroli: {error}</translation>
        </message>
        <message>
            <source>check recorded; next in {minutes:.0f} min</source>
            <translation>kontrola zapisana; następna za {minutes:.0f} min</translation>
        </message>
    </context>
    <context>
        <name>Backup</name>
        <message>
            <source>the backup of {when}</source>
            <translation>kopia zapasowa z {when}</translation>
        </message>
        <message numerus="yes">
            <source>%n card(s)</source>
            <translation>
                <numerusform>%n tabela</numerusform>
                <numerusform>%n tabele</numerusform>
                <numerusform>%n tabel</numerusform>
            </translation>
        </message>
        <message>
            <source>the backup of {when} ({cards})</source>
            <translation>kopia zapasowa z {when} ({cards})</translation>
        </message>
        <message>
            <source>No backup was made at start: {error}</source>
            <translation>Przy uruchomieniu nie utworzono kopii zapasowej: {error}</translation>
        </message>
    </context>
    <context>
        <name>BackupDialog</name>
        <message numerus="yes">
            <source>%n byte(s)</source>
            <translation>
                <numerusform>%n bajt</numerusform>
                <numerusform>%n bajty</numerusform>
                <numerusform>%n bajtów</numerusform>
            </translation>
        </message>
        <message>
            <source>{size:.0f} kB</source>
            <translation>{size:.0f} kB</translation>
        </message>
        <message>
            <source>{size:.1f} MB</source>
            <translation>{size:.1f} MB</translation>
        </message>
        <message>
            <source>Restore from backup</source>
            <translation>Przywracanie z kopii zapasowej</translation>
        </message>
        <message>
            <source>Choose the backup to put back in place of the compass log. The log as it is now is backed up first, so a restore can be undone by restoring that backup.</source>
            <translation>Wybierz kopię zapasową, która zastąpi dziennik kompasu. Obecny dziennik zostanie najpierw zapisany w kopii zapasowej, więc przywrócenie można cofnąć, przywracając tę kopię.</translation>
        </message>
        <message>
            <source>Taken</source>
            <translation>Utworzona</translation>
        </message>
        <message>
            <source>Size</source>
            <translation>Rozmiar</translation>
        </message>
        <message>
            <source>Cards</source>
            <translation>Tabele</translation>
        </message>
        <message>
            <source>Vessels</source>
            <translation>Statki</translation>
        </message>
        <message>
            <source>In {folder}</source>
            <translation>W folderze {folder}</translation>
        </message>
        <message>
            <source>&amp;Restore…</source>
            <translation>&amp;Przywróć…</translation>
        </message>
        <message>
            <source>Replace the compass log with {backup}?

The log as it is now is backed up first: restoring that backup undoes this.</source>
            <translation>Zastąpić dziennik kompasu przez {backup}?

Obecny dziennik zostanie najpierw zapisany w kopii zapasowej: jej przywrócenie cofnie zmianę.</translation>
        </message>
        <message>
            <source>Restore the latest backup, {backup}?</source>
            <translation>Przywrócić najnowszą kopię zapasową ({backup})?</translation>
        </message>
        <message>
            <source>There is no backup to restore.</source>
            <translation>Brak kopii zapasowej do przywrócenia.</translation>
        </message>
        <message>
            <source>The compass log was damaged</source>
            <translation>Dziennik kompasu został uszkodzony</translation>
        </message>
    </context>
    <context>
        <name>Book</name>
        <message numerus="yes">
            <source>%n deflector reading(s) left out: the card has no λ; their deviations are used</source>
            <translation>
                <numerusform>%n odczyt deflektora pominięty: tabela nie ma λ; ich dewiacje są użyte</numerusform>
                <numerusform>%n odczyty deflektora pominięte: tabela nie ma λ; ich dewiacje są użyte</numerusform>
                <numerusform>%n odczytów deflektora pominiętych: tabela nie ma λ; ich dewiacje są użyte</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n deflector reading(s) left out: it has no shore reading; their deviations are used</source>
            <translation>
                <numerusform>%n odczyt deflektora pominięty: brak odczytu na lądzie; ich dewiacje są użyte</numerusform>
                <numerusform>%n odczyty deflektora pominięte: brak odczytu na lądzie; ich dewiacje są użyte</numerusform>
                <numerusform>%n odczytów deflektora pominiętych: brak odczytu na lądzie; ich dewiacje są użyte</numerusform>
            </translation>
        </message>
        <message>
            <source>{heading} (or {opposite})</source>
            <translation>{heading} (lub {opposite})</translation>
        </message>
        <message>
            <source>on {headings}</source>
            <translation>na KK {headings}</translation>
        </message>
        <message>
            <source>between {low} and {high}</source>
            <translation>na KK od {low} do {high}</translation>
        </message>
        <message>
            <source>check the compass error on two headings about 90° apart (or on one with a deflector reading)</source>
            <translation>wyznacz poprawkę kompasu na dwóch kursach różniących się o około 90° (lub na jednym, z odczytem deflektora)</translation>
        </message>
        <message>
            <source>check the compass error on two headings about 90° apart</source>
            <translation>wyznacz poprawkę kompasu na dwóch kursach różniących się o około 90°</translation>
        </message>
        <message>
            <source>check on {heading} next</source>
            <translation>następną kontrolę wykonaj na KK {heading}</translation>
        </message>
        <message>
            <source>the checks scatter {factor:.1f} times more than the instruments' errors allow (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the 99 % limit): the standard errors are scaled by it; look for a sign entered the wrong way (E/W), a mistyped heading, or A, D, E changed since the card (a swing is then due)</source>
            <translation>rozrzut kontroli jest {factor:.1f} razy większy, niż pozwalają błędy przyrządów (χ² = {chi2:.1f} przy {dof} stopniach swobody, poza granicą 99 %): błędy średnie zostały odpowiednio powiększone; sprawdź, czy znak nie został wpisany odwrotnie (E/W), czy kurs nie ma literówki, lub czy A, D, E nie zmieniły się od sporządzenia tabeli (wtedy potrzebne jest wyznaczenie dewiacji na ośmiu kursach)</translation>
        </message>
        <message>
            <source>Check on {heading} next: the checks {on} cannot separate B and C well (geometry {geometry:.1f}, more than {limit:g}); it would fix B and C to ±{std:.1f}°.</source>
            <translation>Następną kontrolę wykonaj na KK {heading}: kontrole {on} słabo rozdzielają B i C (geometria {geometry:.1f}, więcej niż {limit:g}); wyznaczy ona B i C z dokładnością ±{std:.1f}°.</translation>
        </message>
        <message>
            <source>Check on {heading} next: the card may be off by more than the tolerance, not yet certainly; it would fix B and C to ±{std:.1f}°.</source>
            <translation>Następną kontrolę wykonaj na KK {heading}: tabela może odbiegać o więcej niż tolerancja, lecz nie jest to jeszcze pewne; kontrola wyznaczy B i C z dokładnością ±{std:.1f}°.</translation>
        </message>
        <message>
            <source>The check on {heading} at {time} lies {score:.1f}σ from the others: check it, or exclude it.</source>
            <translation>Kontrola na KK {heading} o {time} odbiega od pozostałych o {score:.1f}σ: sprawdź ją lub wyłącz.</translation>
        </message>
        <message>
            <source>B has moved {delta:+.1f}° ± {std:.1f}°</source>
            <translation>B zmienił się o {delta:+.1f}° ± {std:.1f}°</translation>
        </message>
        <message>
            <source>C has moved {delta:+.1f}° ± {std:.1f}°</source>
            <translation>C zmienił się o {delta:+.1f}° ± {std:.1f}°</translation>
        </message>
        <message>
            <source>B has moved {b:+.1f}° ± {b_std:.1f}° and C {c:+.1f}° ± {c_std:.1f}°</source>
            <translation>B zmienił się o {b:+.1f}° ± {b_std:.1f}°, a C o {c:+.1f}° ± {c_std:.1f}°</translation>
        </message>
        <message numerus="yes">
            <source>No checks to use yet (%n excluded): {advice}</source>
            <translation>
                <numerusform>Brak jeszcze kontroli do użycia (%n wyłączona): {advice}</numerusform>
                <numerusform>Brak jeszcze kontroli do użycia (%n wyłączone): {advice}</numerusform>
                <numerusform>Brak jeszcze kontroli do użycia (%n wyłączonych): {advice}</numerusform>
            </translation>
        </message>
        <message>
            <source>No checks to use yet: {advice}</source>
            <translation>Brak jeszcze kontroli do użycia: {advice}</translation>
        </message>
        <message>
            <source>Too few checks to fix B and C ({count}, {where}): {advice}</source>
            <translation>Za mało kontroli, by wyznaczyć B i C ({count}, {where}): {advice}</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s)</source>
            <translation>
                <numerusform>%n kontrola</numerusform>
                <numerusform>%n kontrole</numerusform>
                <numerusform>%n kontroli</numerusform>
            </translation>
        </message>
        <message>
            <source>tolerance {tolerance:g}°</source>
            <translation>tolerancja {tolerance:g}°</translation>
        </message>
        <message>
            <source>check on a heading about 90° from these</source>
            <translation>wykonaj kontrolę na kursie różniącym się od tych o około 90°</translation>
        </message>
        <message>
            <source>Too few well-spread checks to fix B and C ({count}, {where}): {heading}</source>
            <translation>Za mało dobrze rozłożonych kontroli, by wyznaczyć B i C ({count}, {where}): {heading}</translation>
        </message>
        <message>
            <source>{moved} since the card: the card is off by up to {change:.1f}° ({tolerance}); restore B and C with the corrector magnets or issue a new card</source>
            <translation>{moved} od sporządzenia tabeli: tabela odbiega do {change:.1f}° ({tolerance}); przywróć B i C magnesami kompensacyjnymi lub wydaj nową tabelę</translation>
        </message>
        <message>
            <source>The card may be off by up to {change:.1f}° ± {std:.1f}° ({tolerance}), not yet certainly: check on {heading} next</source>
            <translation>Tabela może odbiegać do {change:.1f}° ± {std:.1f}° ({tolerance}), lecz nie jest to jeszcze pewne: następną kontrolę wykonaj na KK {heading}</translation>
        </message>
        <message>
            <source>The card may be off by up to {change:.1f}° ± {std:.1f}° ({tolerance}), not yet certainly</source>
            <translation>Tabela może odbiegać do {change:.1f}° ± {std:.1f}° ({tolerance}), lecz nie jest to jeszcze pewne</translation>
        </message>
        <message numerus="yes">
            <source>The book agrees with the card (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° from %n check(s); the table would change by at most {change:.1f}°, {tolerance})</source>
            <translation>
                <numerusform>Rejestr zgadza się z tabelą (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° z %n kontroli; tabela zmieniłaby się najwyżej o {change:.1f}°, {tolerance})</numerusform>
                <numerusform>Rejestr zgadza się z tabelą (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° z %n kontroli; tabela zmieniłaby się najwyżej o {change:.1f}°, {tolerance})</numerusform>
                <numerusform>Rejestr zgadza się z tabelą (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° z %n kontroli; tabela zmieniłaby się najwyżej o {change:.1f}°, {tolerance})</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>BookReport</name>
        <message>
            <source>EXCLUDED</source>
            <translation>WYŁĄCZONE</translation>
        </message>
        <message>
            <source>AUTO</source>
            <translation>AUTO</translation>
        </message>
        <message>
            <source>leading line</source>
            <translation>nabieżnik</translation>
        </message>
        <message>
            <source>distant object</source>
            <translation>odległy obiekt</translation>
        </message>
        <message>
            <source>gyrocompass</source>
            <translation>żyrokompas</translation>
        </message>
        <message>
            <source>GNSS heading</source>
            <translation>kurs z GNSS</translation>
        </message>
        <message>
            <source>deviation typed</source>
            <translation>dewiacja wpisana</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>ciało niebieskie</translation>
        </message>
        <message>
            <source>No.</source>
            <translation>Nr</translation>
        </message>
        <message>
            <source>Date
UTC</source>
            <translation>Data
UTC</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Pozycja</translation>
        </message>
        <message>
            <source>Course
compass</source>
            <translation>Kurs
komp.</translation>
        </message>
        <message>
            <source>Observed
(bearing of)</source>
            <translation>Obserwowano
(namiar na)</translation>
        </message>
        <message>
            <source>True</source>
            <translation>Rzecz.</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>Magn.</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>Kompas</translation>
        </message>
        <message>
            <source>Varia-
tion</source>
            <translation>Dekli-
nacja</translation>
        </message>
        <message>
            <source>Compass
error</source>
            <translation>Popr.
komp.</translation>
        </message>
        <message>
            <source>Devia-
tion</source>
            <translation>Dewia-
cja</translation>
        </message>
        <message>
            <source>Card
dev.</source>
            <translation>Dew.
tabeli</translation>
        </message>
        <message>
            <source>Differ-
ence</source>
            <translation>Róż-
nica</translation>
        </message>
        <message>
            <source>Observer</source>
            <translation>Obserwator</translation>
        </message>
        <message>
            <source>Remarks</source>
            <translation>Uwagi</translation>
        </message>
        <message>
            <source>celestial body</source>
            <translation>ciało niebieskie</translation>
        </message>
        <message>
            <source>alt. {altitude:.1f}°</source>
            <translation>wys. {altitude:.1f}°</translation>
        </message>
        <message>
            <source>gyro {heading}</source>
            <translation>żyro {heading}</translation>
        </message>
        <message>
            <source>error {error}</source>
            <translation>popr. {error}</translation>
        </message>
        <message>
            <source>gyro heading</source>
            <translation>kurs żyrokompasowy</translation>
        </message>
        <message>
            <source>deflector {force:.1f} (ashore {shore:.1f})</source>
            <translation>deflektor {force:.1f} (na lądzie {shore:.1f})</translation>
        </message>
        <message>
            <source>deflector {force:.1f}</source>
            <translation>deflektor {force:.1f}</translation>
        </message>
        <message>
            <source>full</source>
            <translation>pełna kompensacja</translation>
        </message>
        <message>
            <source>update</source>
            <translation>aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>lambda</source>
            <translation>λ z deflektora</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>import</translation>
        </message>
        <message>
            <source>Card in force: none — the checks are printed without the card's deviation.</source>
            <translation>Obowiązująca tabela: brak — kontrole wydrukowano bez dewiacji z tabeli.</translation>
        </message>
        <message>
            <source>Card in force: card {number} of {date} ({kind})</source>
            <translation>Obowiązująca tabela: nr {number} z {date} ({kind})</translation>
        </message>
        <message>
            <source>Card in force: card of {date} ({kind})</source>
            <translation>Obowiązująca tabela: z {date} ({kind})</translation>
        </message>
        <message>
            <source>, valid until {date}</source>
            <translation>, ważna do {date}</translation>
        </message>
        <message numerus="yes">
            <source>From %n check(s): B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (correlation {corr:+.2f}); since the card ΔB {dB}, ΔC {dC}; its table off by up to {change:.1f}° (tolerance {tolerance:g}°).</source>
            <translation>
                <numerusform>Z %n kontroli: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (korelacja {corr:+.2f}); od sporządzenia tabeli ΔB {dB}, ΔC {dC}; tabela odbiega o do {change:.1f}° (tolerancja {tolerance:g}°).</numerusform>
                <numerusform>Z %n kontroli: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (korelacja {corr:+.2f}); od sporządzenia tabeli ΔB {dB}, ΔC {dC}; tabela odbiega o do {change:.1f}° (tolerancja {tolerance:g}°).</numerusform>
                <numerusform>Z %n kontroli: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (korelacja {corr:+.2f}); od sporządzenia tabeli ΔB {dB}, ΔC {dC}; tabela odbiega o do {change:.1f}° (tolerancja {tolerance:g}°).</numerusform>
            </translation>
        </message>
        <message>
            <source>COMPASS ERROR BOOK</source>
            <translation>REJESTR POPRAWEK KOMPASU</translation>
        </message>
        <message>
            <source>page {number} of {total}</source>
            <translation>str. {number} z {total}</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) of {first} to {last}</source>
            <translation>
                <numerusform>%n kontrola od {first} do {last}</numerusform>
                <numerusform>%n kontrole od {first} do {last}</numerusform>
                <numerusform>%n kontroli od {first} do {last}</numerusform>
            </translation>
        </message>
        <message>
            <source>({excluded} excluded, {automatic} automatic)</source>
            <translation>(wyłączonych {excluded}, automatycznych {automatic})</translation>
        </message>
        <message>
            <source>No checks recorded.</source>
            <translation>Brak kontroli.</translation>
        </message>
        <message>
            <source>Vessel: {vessel}</source>
            <translation>Statek: {vessel}</translation>
        </message>
        <message>
            <source>Compass: {compass}.   {span}</source>
            <translation>Kompas: {compass}.   {span}</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) in the compass log cannot be read and are not printed here (kept in the log untouched).</source>
            <translation>
                <numerusform>%n kontrola w dzienniku kompasu jest nieczytelna i nie została tu wydrukowana (w dzienniku pozostaje nienaruszona).</numerusform>
                <numerusform>%n kontrole w dzienniku kompasu są nieczytelne i nie zostały tu wydrukowane (w dzienniku pozostają nienaruszone).</numerusform>
                <numerusform>%n kontroli w dzienniku kompasu jest nieczytelnych i nie zostały tu wydrukowane (w dzienniku pozostają nienaruszone).</numerusform>
            </translation>
        </message>
        <message>
            <source>Verdict: {verdict}</source>
            <translation>Ocena: {verdict}</translation>
        </message>
        <message>
            <source>Compass error book — {vessel} — {compass}</source>
            <translation>Rejestr poprawek kompasu — {vessel} — {compass}</translation>
        </message>
        <message>
            <source>No checks of the compass error recorded yet.</source>
            <translation>Nie zapisano jeszcze żadnych kontroli poprawki kompasu.</translation>
        </message>
        <message>
            <source>Compass error = true − compass; deviation = magnetic − compass (E +, W −); variation E +. True, magnetic and compass: the bearing observed (body, leading line, object) or the heading (gyro, GNSS). Card dev.: the card in force at the compass course; difference = deviation − card. {auto}: recorded from the heading feed. {excluded} (struck through): kept in the book, left out of the estimate. compass_gui {version}.</source>
            <translation>Poprawka kompasu = rzeczywisty − kompasowy; dewiacja = magnetyczny − kompasowy (E +, W −); deklinacja E +. Rzecz., magn. i kompas: obserwowany namiar (ciało niebieskie, nabieżnik, obiekt) lub kurs (żyro, GNSS). Dew. tabeli: dewiacja obowiązującej tabeli na kursie kompasowym; różnica = dewiacja − tabela. {auto}: zapisano z łącza NMEA. {excluded} (przekreślone): zachowane w rejestrze, pominięte w ocenie. compass_gui {version}.</translation>
        </message>
    </context>
    <context>
        <name>BookView</name>
        <message>
            <source>Time
(UTC)</source>
            <translation>Czas
(UTC)</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Pozycja</translation>
        </message>
        <message>
            <source>Compass
(°)</source>
            <translation>KK
(°)</translation>
        </message>
        <message>
            <source>From</source>
            <translation>Źródło</translation>
        </message>
        <message>
            <source>Deviation
(°, E +)</source>
            <translation>Dewiacja
(°, E +)</translation>
        </message>
        <message>
            <source>Card
(°)</source>
            <translation>Tabela
(°)</translation>
        </message>
        <message>
            <source>Differ-
ence (°)</source>
            <translation>Róż-
nica (°)</translation>
        </message>
        <message>
            <source>Deflec-
tor</source>
            <translation>Deflek-
tor</translation>
        </message>
        <message>
            <source>Mark</source>
            <translation>Znacznik</translation>
        </message>
        <message>
            <source>Single-heading &amp;update…</source>
            <translation>&amp;Aktualizacja na jednym kursie…</translation>
        </message>
        <message>
            <source>Restore B and C with the corrector magnets on one heading (the update wizard)</source>
            <translation>Przywróć B i C magnesami kompensacyjnymi na jednym kursie (kreator aktualizacji)</translation>
        </message>
        <message>
            <source>&amp;New card from the book…</source>
            <translation>&amp;Nowa tabela z rejestru…</translation>
        </message>
        <message>
            <source>Issue a card with B and C as the book finds them (asks first)</source>
            <translation>Wydaj tabelę dewiacji z B i C wyznaczonymi z rejestru poprawek (najpierw zapyta)</translation>
        </message>
        <message>
            <source>&amp;Print…</source>
            <translation>&amp;Drukuj…</translation>
        </message>
        <message>
            <source>Save as P&amp;DF…</source>
            <translation>Zapisz jako P&amp;DF…</translation>
        </message>
        <message>
            <source>The book's pages in the print preview</source>
            <translation>Strony rejestru poprawek w podglądzie wydruku</translation>
        </message>
        <message>
            <source>who observed (kept)</source>
            <translation>kto obserwował (zapamiętane)</translation>
        </message>
        <message>
            <source>ashore, e.g. 44.4 (kept)</source>
            <translation>na lądzie, np. 44,4 (zapamiętane)</translation>
        </message>
        <message>
            <source>&amp;Record the check (Enter)</source>
            <translation>&amp;Zapisz kontrolę (Enter)</translation>
        </message>
        <message>
            <source>A check of the compass error</source>
            <translation>Kontrola poprawki kompasu</translation>
        </message>
        <message>
            <source>Leave &amp;out of the estimate</source>
            <translation>&amp;Wyłącz z oceny</translation>
        </message>
        <message>
            <source>Record checks &amp;automatically (every {minutes:g} min on a steady heading)</source>
            <translation>Zapisuj kontrole &amp;automatycznie (co {minutes:g} min na stałym kursie)</translation>
        </message>
        <message>
            <source>From the feed's magnetic compass heading (HDG/HDM) and the gyro's true heading (HDT/THS), both fresh, with the variation of the World Magnetic Model at the feed's position: deviation = true − variation − compass</source>
            <translation>Z aktualnych kursów z łącza NMEA: kursu kompasu magnetycznego (HDG/HDM) i kursu rzeczywistego żyrokompasu (HDT/THS), z deklinacją według World Magnetic Model w pozycji z łącza: dewiacja = KR − deklinacja − KK</translation>
        </message>
        <message>
            <source>optional: 41.2 41.5</source>
            <translation>opcjonalnie: 41,2 41,5</translation>
        </message>
        <message>
            <source>Deflector as&amp;hore:</source>
            <translation>Deflektor na &amp;lądzie:</translation>
        </message>
        <message>
            <source>O&amp;bserver:</source>
            <translation>O&amp;bserwator:</translation>
        </message>
        <message>
            <source>The book cannot be read: {reason}</source>
            <translation>Nie można odczytać rejestru poprawek: {reason}</translation>
        </message>
        <message>
            <source>typed</source>
            <translation>wpis</translation>
        </message>
        <message>
            <source>transit</source>
            <translation>nabieżnik</translation>
        </message>
        <message>
            <source>object</source>
            <translation>obiekt</translation>
        </message>
        <message>
            <source>gyro</source>
            <translation>żyro</translation>
        </message>
        <message>
            <source>GNSS</source>
            <translation>GNSS</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>astro</translation>
        </message>
        <message>
            <source>auto</source>
            <translation>auto</translation>
        </message>
        <message>
            <source>out</source>
            <translation>wył.</translation>
        </message>
        <message>
            <source>Recorded automatically from the feed.</source>
            <translation>Zapisana automatycznie z łącza NMEA.</translation>
        </message>
        <message>
            <source>Left out of the estimate.</source>
            <translation>Wyłączona z oceny.</translation>
        </message>
        <message>
            <source>{checks}, {used} in the estimate.</source>
            <translation>{checks}, w ocenie: {used}.</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) in the book</source>
            <translation>
                <numerusform>%n kontrola w rejestrze</numerusform>
                <numerusform>%n kontrole w rejestrze</numerusform>
                <numerusform>%n kontroli w rejestrze</numerusform>
            </translation>
        </message>
        <message>
            <source>No checks in the book yet.</source>
            <translation>W rejestrze nie ma jeszcze kontroli.</translation>
        </message>
        <message>
            <source>Take &amp;into the estimate</source>
            <translation>W&amp;łącz do oceny</translation>
        </message>
        <message>
            <source>Choose a compass in the navigator to see its book.</source>
            <translation>Wybierz kompas w nawigatorze, aby zobaczyć jego rejestr poprawek.</translation>
        </message>
        <message>
            <source>No verdict yet: the book needs a card in force and checks since it.</source>
            <translation>Brak jeszcze oceny: potrzebna jest obowiązująca tabela dewiacji i kontrole wykonane po jej wydaniu.</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Nie zapisano: {reason}</translation>
        </message>
        <message>
            <source>Recorded: {deviation} on compass heading {heading}.</source>
            <translation>Zapisano: {deviation} na kursie kompasowym {heading}.</translation>
        </message>
        <message>
            <source>Not changed: {reason}</source>
            <translation>Nie zmieniono: {reason}</translation>
        </message>
        <message>
            <source>Automatic checks need the feed's magnetic compass heading (HDG or HDM) and the gyro's (HDT or THS), both fresh (Tools → Heading feed…).</source>
            <translation>Automatyczne kontrole wymagają aktualnych kursów z łącza NMEA: kompasu magnetycznego (HDG lub HDM) i żyrokompasu (HDT lub THS) (Narzędzia → Łącze NMEA…).</translation>
        </message>
        <message>
            <source>Waiting for a steady heading…</source>
            <translation>Oczekiwanie na stały kurs…</translation>
        </message>
        <message>
            <source>not recorded: {reason}</source>
            <translation>nie zapisano: {reason}</translation>
        </message>
    </context>
    <context>
        <name>CardReport</name>
        <message>
            <source>Full compensation</source>
            <translation>Pełna kompensacja</translation>
        </message>
        <message>
            <source>Single-heading update</source>
            <translation>Aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>λ determined with the deflector</source>
            <translation>λ wyznaczony deflektorem</translation>
        </message>
        <message>
            <source>Card issued</source>
            <translation>Tabela wydana</translation>
        </message>
        <message>
            <source>leading line</source>
            <translation>nabieżnik</translation>
        </message>
        <message>
            <source>distant object</source>
            <translation>odległy obiekt</translation>
        </message>
        <message>
            <source>gyrocompass</source>
            <translation>żyrokompas</translation>
        </message>
        <message>
            <source>GNSS heading</source>
            <translation>kurs z GNSS</translation>
        </message>
        <message>
            <source>direct</source>
            <translation>bezpośrednio</translation>
        </message>
        <message>
            <source>celestial bearing</source>
            <translation>namiar ciała niebieskiego</translation>
        </message>
        <message>
            <source>NOT ADJUSTED</source>
            <translation>BEZ KOMPENSACJI</translation>
        </message>
        <message>
            <source>PROVISIONAL</source>
            <translation>TYMCZASOWA</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}° in use now; the card recorded none) on compass heading {heading}: BEYOND THE LIMIT</source>
            <translation>Największa dewiacja resztkowa {largest}° (limit {limit:g}° obowiązujący obecnie; tabela go nie zapisała) na KK {heading}: POZA LIMITEM</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}° in use now; the card recorded none) on compass heading {heading}: within the limit</source>
            <translation>Największa dewiacja resztkowa {largest}° (limit {limit:g}° obowiązujący obecnie; tabela go nie zapisała) na KK {heading}: w granicach limitu</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}°) on compass heading {heading}: BEYOND THE LIMIT</source>
            <translation>Największa dewiacja resztkowa {largest}° (limit {limit:g}°) na KK {heading}: POZA LIMITEM</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}°) on compass heading {heading}: within the limit</source>
            <translation>Największa dewiacja resztkowa {largest}° (limit {limit:g}°) na KK {heading}: w granicach limitu</translation>
        </message>
        <message>
            <source>Off by up to {off:.1f}° (tolerance {tolerance:g}°); the correctors were not moved.</source>
            <translation>Odchyłka do {off:.1f}° (tolerancja {tolerance:g}°); korektorów nie przestawiano.</translation>
        </message>
        <message>
            <source>B and C restored, not yet confirmed by a check observation.</source>
            <translation>B i C przywrócone, jeszcze niepotwierdzone obserwacją kontrolną.</translation>
        </message>
        <message>
            <source>The check observation contradicts this card: swing the ship.</source>
            <translation>Obserwacja kontrolna przeczy tej tabeli: wyznacz dewiację na ośmiu kursach.</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° exceeds the limit {limit:g}°.</source>
            <translation>Największa dewiacja resztkowa {largest}° przekracza limit {limit:g}°.</translation>
        </message>
        <message>
            <source>The compass needs adjusting.</source>
            <translation>Kompas wymaga kompensacji.</translation>
        </message>
        <message>
            <source>none recorded</source>
            <translation>nie zapisano</translation>
        </message>
        <message>
            <source>IMO {imo}</source>
            <translation>IMO {imo}</translation>
        </message>
        <message>
            <source>Call sign {call_sign}</source>
            <translation>Sygnał wywoławczy {call_sign}</translation>
        </message>
        <message>
            <source>dip {dip:.1f}°</source>
            <translation>incl. {dip:.1f}°</translation>
        </message>
        <message>
            <source>Z {blank} µT or dip {blank}°</source>
            <translation>Z {blank} µT lub incl. {blank}°</translation>
        </message>
        <message>
            <source>Position of the swing</source>
            <translation>Miejsce wyznaczenia</translation>
        </message>
        <message>
            <source>Earth's field there</source>
            <translation>Pole magnetyczne Ziemi</translation>
        </message>
        <message>
            <source>Variation used</source>
            <translation>Deklinacja</translation>
        </message>
        <message>
            <source>Deviation found by</source>
            <translation>Dewiację wyznaczono</translation>
        </message>
        <message>
            <source>Circuits</source>
            <translation>Obwody</translation>
        </message>
        <message>
            <source>Changeable errors</source>
            <translation>Zmienne wpływy</translation>
        </message>
        <message>
            <source>Notes</source>
            <translation>Uwagi</translation>
        </message>
        <message>
            <source>Compass adjuster</source>
            <translation>Kompensator (dewiator)</translation>
        </message>
        <message>
            <source>Master</source>
            <translation>Kapitan</translation>
        </message>
        <message>
            <source>, S/N {serial}</source>
            <translation>, nr fabr. {serial}</translation>
        </message>
        <message>
            <source>{made} by {observer}</source>
            <translation>{made}; wykonał {observer}</translation>
        </message>
        <message>
            <source>Single-heading update of card {number} of {date}</source>
            <translation>Aktualizacja na jednym kursie tabeli nr {number} z {date}</translation>
        </message>
        <message>
            <source>{made}: on compass heading {heading} deviation {deviation} ({source}), deflector {force:.1f} (ashore {shore:.1f}); B found {B}, C found {C}. {verdict}</source>
            <translation>{made}: na KK {heading} dewiacja {deviation} ({source}), deflektor {force:.1f} (na lądzie {shore:.1f}); wyznaczono B {B}, C {C}. {verdict}</translation>
        </message>
        <message>
            <source>Valid until {date}</source>
            <translation>Ważna do {date}</translation>
        </message>
        <message>
            <source>Validity: as the adjuster decides</source>
            <translation>Ważność: według decyzji kompensatora</translation>
        </message>
        <message>
            <source>{valid} (validity extended by the update)</source>
            <translation>{valid} (ważność przedłużona aktualizacją)</translation>
        </message>
        <message>
            <source>{valid} — NOT extended: THE COMPASS NEEDS ADJUSTING (off by up to {off:.1f}°, tolerance {tolerance:g}°)</source>
            <translation>{valid} — NIE przedłużona: KOMPAS WYMAGA KOMPENSACJI (odchyłka do {off:.1f}°, tolerancja {tolerance:g}°)</translation>
        </message>
        <message>
            <source>{valid} — NOT extended by the update (see above)</source>
            <translation>{valid} — NIE przedłużona aktualizacją (patrz wyżej)</translation>
        </message>
        <message>
            <source>MAGNETIC COMPASS DEVIATION CARD — card {number}</source>
            <translation>TABELA DEWIACJI KOMPASU MAGNETYCZNEGO — nr {number}</translation>
        </message>
        <message>
            <source>MAGNETIC COMPASS DEVIATION CARD</source>
            <translation>TABELA DEWIACJI KOMPASU MAGNETYCZNEGO</translation>
        </message>
        <message>
            <source>Place: {place}     Date: {date}</source>
            <translation>Miejsce: {place}     Data: {date}</translation>
        </message>
        <message>
            <source>not determined</source>
            <translation>nie wyznaczono</translation>
        </message>
        <message>
            <source>Single-heading updates need λ: determine it with the deflector.</source>
            <translation>Aktualizacja na jednym kursie wymaga λ: wyznacz go deflektorem.</translation>
        </message>
        <message>
            <source>Fore-and-aft magnets (B)</source>
            <translation>Magnesy wzdłużne (B)</translation>
        </message>
        <message>
            <source>Athwartship magnets (C)</source>
            <translation>Magnesy poprzeczne (C)</translation>
        </message>
        <message>
            <source>Spheres (D)</source>
            <translation>Kule (D)</translation>
        </message>
        <message>
            <source>Flinders bar</source>
            <translation>Pręt Flindersa</translation>
        </message>
        <message>
            <source>Heeling magnet</source>
            <translation>Magnes przechyłowy</translation>
        </message>
        <message>
            <source>… (continued in the compass log)</source>
            <translation>… (ciąg dalszy w dzienniku kompasu)</translation>
        </message>
        <message>
            <source>{label}:</source>
            <translation>{label}:</translation>
        </message>
        <message>
            <source>Vessel:</source>
            <translation>Statek:</translation>
        </message>
        <message>
            <source>Compass:</source>
            <translation>Kompas:</translation>
        </message>
        <message>
            <source>Coefficients A–E (harmonics of the curve)</source>
            <translation>Współczynniki A–E (harmoniczne krzywej)</translation>
        </message>
        <message>
            <source>exact: {coefficients}</source>
            <translation>dokładne: {coefficients}</translation>
        </message>
        <message>
            <source>Shielding coefficient λ = {lam}</source>
            <translation>Współczynnik ekranowania λ = {lam}</translation>
        </message>
        <message>
            <source>Correctors</source>
            <translation>Korektory</translation>
        </message>
        <message>
            <source>Deviation by COMPASS heading</source>
            <translation>Dewiacja według kursu KOMPASOWEGO</translation>
        </message>
        <message>
            <source>By MAGNETIC heading (course to steer)</source>
            <translation>Według kursu MAGNETYCZNEGO (kurs do sterowania)</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>KK</translation>
        </message>
        <message>
            <source>Dev.</source>
            <translation>δ</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>KM</translation>
        </message>
        <message>
            <source>Deviation E easterly (+), W westerly (−): magnetic = compass + deviation. Exact deviation model; compass_gui {version}.</source>
            <translation>Dewiacja E wschodnia (+), W zachodnia (−): KM = KK + dewiacja. Dokładny model dewiacji; compass_gui {version}.</translation>
        </message>
        <message>
            <source>deviation from the card's coefficients</source>
            <translation>dewiacja ze współczynników tabeli</translation>
        </message>
        <message>
            <source>observed before the update</source>
            <translation>obserwowano przed aktualizacją</translation>
        </message>
        <message>
            <source>observed</source>
            <translation>obserwowano</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Kurs kompasowy (°)</translation>
        </message>
        <message>
            <source>Deviation (°)</source>
            <translation>Dewiacja (°)</translation>
        </message>
    </context>
    <context>
        <name>CardView</name>
        <message>
            <source>full compensation</source>
            <translation>pełna kompensacja</translation>
        </message>
        <message>
            <source>single-heading update</source>
            <translation>aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ z deflektora</translation>
        </message>
        <message>
            <source>No card yet for this compass. Start a full compensation, or import a card.</source>
            <translation>Ten kompas nie ma jeszcze tabeli dewiacji. Rozpocznij pełną kompensację lub zaimportuj tabelę.</translation>
        </message>
        <message>
            <source>Exact (°)</source>
            <translation>Dokładne (°)</translation>
        </message>
        <message>
            <source>Harmonics (°)</source>
            <translation>Harmoniczne (°)</translation>
        </message>
        <message>
            <source>Exact coefficients of the deviation model, in degrees, and the harmonics of the curve that old cards print</source>
            <translation>Dokładne współczynniki modelu dewiacji w stopniach i harmoniczne krzywej drukowane w starych tabelach</translation>
        </message>
        <message>
            <source>Constants M, N, U, V of the simplified single-heading formula</source>
            <translation>Stałe M, N, U, V uproszczonego wzoru aktualizacji na jednym kursie</translation>
        </message>
        <message>
            <source>Coefficients</source>
            <translation>Współczynniki</translation>
        </message>
        <message>
            <source>Shielding factor λ:</source>
            <translation>Współczynnik ekranowania λ:</translation>
        </message>
        <message>
            <source>Simplified formula:</source>
            <translation>Wzór uproszczony:</translation>
        </message>
        <message>
            <source>Correctors</source>
            <translation>Korektory</translation>
        </message>
        <message>
            <source>Fore-and-aft magnets (B):</source>
            <translation>Magnesy wzdłużne (B):</translation>
        </message>
        <message>
            <source>Athwartship magnets (C):</source>
            <translation>Magnesy poprzeczne (C):</translation>
        </message>
        <message>
            <source>Spheres (D):</source>
            <translation>Kule (D):</translation>
        </message>
        <message>
            <source>Flinders bar:</source>
            <translation>Pręt Flindersa:</translation>
        </message>
        <message>
            <source>Heeling magnet:</source>
            <translation>Magnes przechyłowy:</translation>
        </message>
        <message>
            <source>Single-heading update</source>
            <translation>Aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>KK</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>KM</translation>
        </message>
        <message>
            <source>every 10° with 045, 135, …</source>
            <translation>co 10° oraz 045, 135, …</translation>
        </message>
        <message>
            <source>every 15°</source>
            <translation>co 15°</translation>
        </message>
        <message>
            <source>&lt;b&gt;By compass heading&lt;/b&gt; — residual deviation</source>
            <translation>&lt;b&gt;Według kursu kompasowego&lt;/b&gt; — dewiacja resztkowa</translation>
        </message>
        <message>
            <source>&lt;b&gt;By magnetic heading&lt;/b&gt; — for the course to steer</source>
            <translation>&lt;b&gt;Według kursu magnetycznego&lt;/b&gt; — do kursu sterowanego</translation>
        </message>
        <message>
            <source>&amp;Table step:</source>
            <translation>&amp;Krok tabeli:</translation>
        </message>
        <message>
            <source>not determined (needed for single-heading updates)</source>
            <translation>nie wyznaczony (potrzebny do aktualizacji na jednym kursie)</translation>
        </message>
        <message>
            <source>M {m:+.2f}°, N {n:.4f}, U {u:+.2f}°, V {v:.4f}</source>
            <translation>M {m:+.2f}°; N {n:.4f}; U {u:+.2f}°; V {v:.4f}</translation>
        </message>
        <message>
            <source>Compass error book: {message}</source>
            <translation>Rejestr poprawek kompasu: {message}</translation>
        </message>
        <message>
            <source>Unfinished: {what} of {started}, not yet a card.</source>
            <translation>Niedokończone: {what} z {started}, jeszcze bez tabeli.</translation>
        </message>
        <message>
            <source>&amp;Resume</source>
            <translation>&amp;Wznów</translation>
        </message>
        <message>
            <source>Resume</source>
            <translation>Wznów</translation>
        </message>
        <message>
            <source>Go on with this survey where it was left</source>
            <translation>Kontynuuj te prace od miejsca przerwania</translation>
        </message>
        <message>
            <source>Full compensation</source>
            <translation>Pełna kompensacja</translation>
        </message>
        <message>
            <source>λ determined with the deflector</source>
            <translation>λ wyznaczony deflektorem</translation>
        </message>
        <message>
            <source>Imported card</source>
            <translation>Import tabeli</translation>
        </message>
        <message>
            <source>Card {number}: {kind}</source>
            <translation>Tabela {number}: {kind}</translation>
        </message>
        <message>
            <source>of card {number} of {date}</source>
            <translation>tabeli {number} z {date}</translation>
        </message>
        <message>
            <source>issued {date}</source>
            <translation>wydana {date}</translation>
        </message>
        <message>
            <source>by {name}</source>
            <translation>sporządził {name}</translation>
        </message>
        <message>
            <source>at {place}</source>
            <translation>miejsce: {place}</translation>
        </message>
        <message>
            <source>(demonstration data)</source>
            <translation>(dane demonstracyjne)</translation>
        </message>
        <message>
            <source>Superseded by a newer card; kept for the record.</source>
            <translation>Zastąpiona nowszą tabelą; zachowana w dokumentacji.</translation>
        </message>
        <message numerus="yes">
            <source>Valid until {date}: expired %n day(s) ago.</source>
            <translation>
                <numerusform>Ważna do {date}: wygasła %n dzień temu.</numerusform>
                <numerusform>Ważna do {date}: wygasła %n dni temu.</numerusform>
                <numerusform>Ważna do {date}: wygasła %n dni temu.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Valid until {date} (%n day(s) left).</source>
            <translation>
                <numerusform>Ważna do {date} (pozostał %n dzień).</numerusform>
                <numerusform>Ważna do {date} (pozostały %n dni).</numerusform>
                <numerusform>Ważna do {date} (pozostało %n dni).</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>The card is %n day(s) old (limit {limit}).</source>
            <translation>
                <numerusform>Tabela ma %n dzień (limit {limit}).</numerusform>
                <numerusform>Tabela ma %n dni (limit {limit}).</numerusform>
                <numerusform>Tabela ma %n dni (limit {limit}).</numerusform>
            </translation>
        </message>
        <message>
            <source>The update did not extend the validity: see below.</source>
            <translation>Aktualizacja nie przedłużyła ważności: patrz niżej.</translation>
        </message>
        <message>
            <source>The compass needs adjusting: the update found the card off by up to {off} (tolerance {tol}); the validity is not extended.</source>
            <translation>Kompas wymaga kompensacji: aktualizacja wykazała odchylenie od tabeli do {off} (tolerancja {tol}); ważność nie została przedłużona.</translation>
        </message>
        <message>
            <source>No λ on this card: a single-heading update needs it. Determine it with the deflector (Compass → λ from the deflector).</source>
            <translation>Tabela nie ma λ, a jest on potrzebny do aktualizacji na jednym kursie. Wyznacz go deflektorem (Kompas → λ z deflektora).</translation>
        </message>
        <message>
            <source>none recorded</source>
            <translation>brak zapisu</translation>
        </message>
        <message>
            <source>Within tolerance: the card was off by at most {off} (tolerance {tol}); no adjustment. The card's validity is extended.</source>
            <translation>W granicach tolerancji: odchylenie od tabeli najwyżej {off} (tolerancja {tol}); bez kompensacji. Ważność tabeli przedłużona.</translation>
        </message>
        <message>
            <source>B and C were restored with the corrector magnets and a check observation confirms the card; its validity is extended.</source>
            <translation>B i C przywrócono magnesami kompensacyjnymi, a obserwacja kontrolna potwierdza tabelę; jej ważność przedłużona.</translation>
        </message>
        <message>
            <source>B and C were restored with the corrector magnets, but no check observation confirms it: the validity is NOT extended. Confirm with a check observation on another heading.</source>
            <translation>B i C przywrócono magnesami kompensacyjnymi, ale brak obserwacji kontrolnej: ważność NIE została przedłużona. Potwierdź obserwacją kontrolną na innym kursie.</translation>
        </message>
        <message>
            <source>⚠ The compass needs adjusting: the card in force was off by up to {off} (tolerance {tol}). The correctors were not moved; this table has B and C as found. The validity is NOT extended.</source>
            <translation>⚠ Kompas wymaga kompensacji: odchylenie od obowiązującej tabeli do {off} (tolerancja {tol}). Korektorów nie przestawiano; ta tabela ma B i C takie, jak wyznaczono. Ważność NIE została przedłużona.</translation>
        </message>
        <message>
            <source>⚠ The check observation does not confirm the card: swing the ship. The validity is NOT extended.</source>
            <translation>⚠ Obserwacja kontrolna nie potwierdza tabeli: wyznacz dewiację na ośmiu kursach. Ważność NIE została przedłużona.</translation>
        </message>
        <message>
            <source>On compass heading {heading}: deviation {deviation}; deflector reading {force:.1f} aboard, {shore:.1f} ashore.</source>
            <translation>Na kursie kompasowym {heading}: dewiacja {deviation}; odczyt deflektora {force:.1f} na statku, {shore:.1f} na lądzie.</translation>
        </message>
        <message>
            <source>B and C as found: B {b}, C {c}; change needed to restore the card: ΔB {db}, ΔC {dc}.</source>
            <translation>Wyznaczone B i C: B {b}, C {c}; zmiana potrzebna do przywrócenia tabeli: ΔB {db}, ΔC {dc}.</translation>
        </message>
    </context>
    <context>
        <name>Celestial</name>
        <message>
            <source>{seconds:g} s of clock error cost {cost} here (the azimuth moves {rate} a minute); for {limit:g}° the time must be right to {duration}</source>
            <translation>błąd zegara o {seconds:g} s kosztuje tu {cost} (azymut zmienia się o {rate} na minutę); dla {limit:g}° czas musi być dokładny do {duration}</translation>
        </message>
        <message>
            <source>{seconds:g} s of clock error cost {cost} here (the azimuth moves {rate} a minute)</source>
            <translation>błąd zegara o {seconds:g} s kosztuje tu {cost} (azymut zmienia się o {rate} na minutę)</translation>
        </message>
        <message>
            <source>less than {least:.3f}°</source>
            <translation>mniej niż {least:.3f}°</translation>
        </message>
        <message>
            <source>{hours:.0f} h</source>
            <translation>{hours:.0f} h</translation>
        </message>
        <message>
            <source>{minutes:.0f} min</source>
            <translation>{minutes:.0f} min</translation>
        </message>
        <message>
            <source>{seconds:.0f} s</source>
            <translation>{seconds:.0f} s</translation>
        </message>
        <message>
            <source>{seconds:.1f} s</source>
            <translation>{seconds:.1f} s</translation>
        </message>
        <message>
            <source>the sun is {altitude:.1f}° high (above {limit:g}°): its azimuth changes fast ({rate:.2f}° a minute) and a bearing this high is hard to take (a tilt of the azimuth circle errs by about its tilt × tan of the altitude); take it lower if you can</source>
            <translation>wysokość Słońca {altitude:.1f}° (powyżej {limit:g}°): jego azymut zmienia się szybko ({rate:.2f}° na minutę), a namiar na tej wysokości jest trudny (przechył namiernika daje błąd około przechył × tg wysokości); jeśli możesz, namierzaj niżej</translation>
        </message>
        <message>
            <source>{body} is {altitude:.1f}° high (above {limit:g}°): its azimuth changes fast ({rate:.2f}° a minute) and a bearing this high is hard to take (a tilt of the azimuth circle errs by about its tilt × tan of the altitude); take it lower if you can</source>
            <translation>wysokość {body} {altitude:.1f}° (powyżej {limit:g}°): azymut zmienia się szybko ({rate:.2f}° na minutę), a namiar na tej wysokości jest trudny (przechył namiernika daje błąd około przechył × tg wysokości); jeśli możesz, namierzaj niżej</translation>
        </message>
        <message>
            <source>the azimuth changes fast: {seconds:g} s of clock error cost {cost:.2f}° here; take the time to the second</source>
            <translation>azymut zmienia się szybko: błąd zegara o {seconds:g} s kosztuje tu {cost:.2f}°; notuj czas z dokładnością do sekundy</translation>
        </message>
        <message>
            <source>the sun neither rises nor sets here today: no amplitude</source>
            <translation>Słońce dziś tu nie wschodzi ani nie zachodzi: brak amplitudy</translation>
        </message>
        <message>
            <source>the amplitude gives {amplitude:05.1f}°, {offset:+.1f}° from the time azimuth: sin A = sin δ / cos φ holds only with the sun's centre on the celestial horizon; with its centre on the visible horizon it errs about 0.4° at 30° latitude, 1° at 50°, up to 2° at 60°. Use the time azimuth</source>
            <translation>z amplitudy {amplitude:05.1f}°, {offset:+.1f}° od azymutu z czasu: sin A = sin δ / cos φ obowiązuje tylko przy środku Słońca na horyzoncie astronomicznym; przy środku na horyzoncie widocznym błąd wynosi około 0,4° na szerokości 30°, 1° na 50°, do 2° na 60°. Używaj azymutu z czasu</translation>
        </message>
        <message>
            <source>the sun is up ({altitude:.0f}° high): {body} can hardly be seen now; check the time (UTC) and the body</source>
            <translation>Słońce jest nad horyzontem (wysokość {altitude:.0f}°): {body} jest teraz raczej niewidoczna; sprawdź czas (UTC) i ciało niebieskie</translation>
        </message>
    </context>
    <context>
        <name>CompassDialog</name>
        <message>
            <source>Compass</source>
            <translation>Kompas</translation>
        </message>
        <message>
            <source>Standard</source>
            <translation>Główny</translation>
        </message>
        <message>
            <source>Steering</source>
            <translation>Sterowy</translation>
        </message>
        <message>
            <source>Spare</source>
            <translation>Zapasowy</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>&amp;Rodzaj:</translation>
        </message>
        <message>
            <source>&amp;Maker:</source>
            <translation>&amp;Producent:</translation>
        </message>
        <message>
            <source>M&amp;odel:</source>
            <translation>M&amp;odel:</translation>
        </message>
        <message>
            <source>&amp;Serial number:</source>
            <translation>Numer &amp;seryjny:</translation>
        </message>
    </context>
    <context>
        <name>ConditionsBox</name>
        <message>
            <source>Conditions printed on the card</source>
            <translation>Warunki drukowane w tabeli</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>&amp;Pozycja:</translation>
        </message>
        <message>
            <source>&amp;H (µT):</source>
            <translation>&amp;H (µT):</translation>
        </message>
        <message>
            <source>&amp;Z (µT):</source>
            <translation>&amp;Z (µT):</translation>
        </message>
        <message>
            <source>or d&amp;ip (°):</source>
            <translation>lub &amp;inklinacja (°):</translation>
        </message>
        <message>
            <source>&amp;Circuits:</source>
            <translation>&amp;Obwody:</translation>
        </message>
        <message>
            <source>Re&amp;marks:</source>
            <translation>&amp;Uwagi:</translation>
        </message>
        <message>
            <source>where the swing was made, e.g. 54°22'N 018°40'E, Gdańsk Bay</source>
            <translation>gdzie wyznaczano dewiację, np. 54°22'N 018°40'E, Zatoka Gdańska</translation>
        </message>
        <message>
            <source>e.g. 18.5</source>
            <translation>np. 18,5</translation>
        </message>
        <message>
            <source>e.g. 47.2</source>
            <translation>np. 47,2</translation>
        </message>
        <message>
            <source>e.g. 68.5</source>
            <translation>np. 68,5</translation>
        </message>
        <message>
            <source>degaussing and electrical circuits, e.g. degaussing off</source>
            <translation>urządzenie demagnetyzujące i obwody elektryczne, np. demagnetyzacja wyłączona</translation>
        </message>
        <message>
            <source>changeable errors: movable gear, cargo, heel</source>
            <translation>błędy zmienne: ruchome wyposażenie, ładunek, przechył</translation>
        </message>
        <message>
            <source>horizontal intensity of the earth's field there, microtesla</source>
            <translation>składowa pozioma pola Ziemi w tym miejscu, mikrotesle</translation>
        </message>
        <message>
            <source>vertical intensity there, microtesla, positive downwards</source>
            <translation>składowa pionowa w tym miejscu, mikrotesle, dodatnia w dół</translation>
        </message>
        <message>
            <source>magnetic dip there, degrees, positive downwards (instead of Z)</source>
            <translation>inklinacja magnetyczna w tym miejscu, stopnie, dodatnia w dół (zamiast Z)</translation>
        </message>
    </context>
    <context>
        <name>ConfirmDelete</name>
        <message>
            <source>Delete</source>
            <translation>Usuń</translation>
        </message>
        <message>
            <source>Delete {what} and everything recorded on it?</source>
            <translation>Usunąć {what} i wszystko, co do niego zapisano?</translation>
        </message>
        <message>
            <source>It has {records}. They will be deleted from the compass log for good; export them first to keep a copy.</source>
            <translation>Zapisy: {records}. Zostaną trwale usunięte z dziennika kompasu; aby zachować kopię, najpierw je wyeksportuj.</translation>
        </message>
        <message>
            <source>Delete {what}?</source>
            <translation>Usunąć {what}?</translation>
        </message>
    </context>
    <context>
        <name>ConverterWidget</name>
        <message>
            <source>53 25.8 N 14 33 E</source>
            <translation>53 25,8 N 14 33 E</translation>
        </message>
        <message>
            <source>The ship's position ({example}): the model's variation there is offered</source>
            <translation>Pozycja statku ({example}): proponowana jest deklinacja modelu w tym miejscu</translation>
        </message>
        <message>
            <source>3.5E, 2°30'W</source>
            <translation>3,5E; 2°30'W</translation>
        </message>
        <message>
            <source>Variation (declination) from the chart: 3.5E, -2, 2°30'W</source>
            <translation>Deklinacja z mapy: 3,5E, -2, 2°30'W</translation>
        </message>
        <message>
            <source>Type a heading here (045, 45.5 or 045°30'); the other two follow</source>
            <translation>Wpisz tu kurs (045, 45,5 lub 045°30'); pozostałe dwa zostaną przeliczone</translation>
        </message>
        <message>
            <source>Compass heading</source>
            <translation>Kurs kompasowy</translation>
        </message>
        <message>
            <source>Magnetic heading</source>
            <translation>Kurs magnetyczny</translation>
        </message>
        <message>
            <source>True heading</source>
            <translation>Kurs rzeczywisty</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>&amp;Pozycja:</translation>
        </message>
        <message>
            <source>&amp;Variation:</source>
            <translation>&amp;Deklinacja:</translation>
        </message>
        <message>
            <source>&amp;Compass:</source>
            <translation>&amp;Kompasowy:</translation>
        </message>
        <message>
            <source>&amp;Magnetic:</source>
            <translation>&amp;Magnetyczny:</translation>
        </message>
        <message>
            <source>&amp;True:</source>
            <translation>&amp;Rzeczywisty:</translation>
        </message>
        <message>
            <source>Deviation:</source>
            <translation>Dewiacja:</translation>
        </message>
        <message>
            <source>No card in view.</source>
            <translation>Nie wybrano tabeli dewiacji.</translation>
        </message>
        <message>
            <source>With card {number} of {date}</source>
            <translation>Według tabeli nr {number} z {date}</translation>
        </message>
        <message>
            <source>{model}: {value} ± {sigma:.1f}° (Ctrl+M)</source>
            <translation>{model}: {value} ± {sigma:.1f}° (Ctrl+M)</translation>
        </message>
        <message>
            <source>The World Magnetic Model's variation at this position today; Ctrl+M puts it into the variation field. The chart's value, typed, overrides it.</source>
            <translation>Deklinacja według World Magnetic Model w tym miejscu na dziś; Ctrl+M wstawia ją do pola deklinacji. Wpisana wartość z mapy ma pierwszeństwo.</translation>
        </message>
        <message>
            <source>Nothing is converted: select a card, or a compass that has one, in the navigator.</source>
            <translation>Nic nie jest przeliczane: wybierz w nawigatorze tabelę dewiacji lub kompas, który ją ma.</translation>
        </message>
        <message>
            <source>Variation</source>
            <translation>Deklinacja</translation>
        </message>
    </context>
    <context>
        <name>Correctors</name>
        <message>
            <source>reduce B by {amount:.1f}°: strengthen the fore-and-aft magnets laid red end forward (raise them or add one), or weaken those laid red end aft; on a corrector with a scale in degrees, lower its reading by {amount:.1f}°</source>
            <translation>zmniejsz B o {amount:.1f}°: wzmocnij magnesy wzdłużne ułożone czerwonym końcem na dziób (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na rufę; na korektorze ze skalą w stopniach zmniejsz odczyt o {amount:.1f}°</translation>
        </message>
        <message>
            <source>increase B by {amount:.1f}°: strengthen the fore-and-aft magnets laid red end aft (raise them or add one), or weaken those laid red end forward; on a corrector with a scale in degrees, raise its reading by {amount:.1f}°</source>
            <translation>zwiększ B o {amount:.1f}°: wzmocnij magnesy wzdłużne ułożone czerwonym końcem na rufę (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na dziób; na korektorze ze skalą w stopniach zwiększ odczyt o {amount:.1f}°</translation>
        </message>
        <message>
            <source>reduce C by {amount:.1f}°: strengthen the athwartship magnets laid red end starboard (raise them or add one), or weaken those laid red end port; on a corrector with a scale in degrees, lower its reading by {amount:.1f}°</source>
            <translation>zmniejsz C o {amount:.1f}°: wzmocnij magnesy poprzeczne ułożone czerwonym końcem na prawą burtę (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na lewą burtę; na korektorze ze skalą w stopniach zmniejsz odczyt o {amount:.1f}°</translation>
        </message>
        <message>
            <source>increase C by {amount:.1f}°: strengthen the athwartship magnets laid red end port (raise them or add one), or weaken those laid red end starboard; on a corrector with a scale in degrees, raise its reading by {amount:.1f}°</source>
            <translation>zwiększ C o {amount:.1f}°: wzmocnij magnesy poprzeczne ułożone czerwonym końcem na lewą burtę (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na prawą burtę; na korektorze ze skalą w stopniach zwiększ odczyt o {amount:.1f}°</translation>
        </message>
        <message>
            <source>reduce D by {amount:.1f}°: move the spheres closer to the compass</source>
            <translation>zmniejsz D o {amount:.1f}°: przysuń kule bliżej kompasu</translation>
        </message>
        <message>
            <source>increase D by {amount:.1f}°: move the spheres away from the compass</source>
            <translation>zwiększ D o {amount:.1f}°: odsuń kule od kompasu</translation>
        </message>
    </context>
    <context>
        <name>Demo</name>
        <message>
            <source>Demonstration vessel</source>
            <translation>Statek demonstracyjny</translation>
        </message>
        <message>
            <source>Demo roads, swinging ground</source>
            <translation>Reda demonstracyjna, poligon dewiacyjny</translation>
        </message>
        <message>
            <source>A. Adjuster (demo)</source>
            <translation>A. Kompensator (demo)</translation>
        </message>
        <message>
            <source>ashore, 50 m from any iron</source>
            <translation>na lądzie, 50 m od wszelkiego żelaza</translation>
        </message>
        <message>
            <source>10 cm</source>
            <translation>10 cm</translation>
        </message>
        <message>
            <source>tray 3 (28 cm below the card)</source>
            <translation>gniazdo 3 (28 cm poniżej róży)</translation>
        </message>
        <message>
            <source>tray 2 (33 cm below the card)</source>
            <translation>gniazdo 2 (33 cm poniżej róży)</translation>
        </message>
        <message>
            <source>2 × 12 cm, 31 cm from the card centre</source>
            <translation>2 × 12 cm, 31 cm od środka róży</translation>
        </message>
        <message>
            <source>15 cm, forward of the binnacle</source>
            <translation>15 cm, przed kolumną kompasową</translation>
        </message>
        <message>
            <source>1, red end up, 26 cm below the card</source>
            <translation>1, czerwonym końcem do góry, 26 cm poniżej róży</translation>
        </message>
        <message>
            <source>Demo roads</source>
            <translation>Reda demonstracyjna</translation>
        </message>
        <message>
            <source>Demonstration data made by the ship simulator.</source>
            <translation>Dane demonstracyjne z symulatora statku.</translation>
        </message>
        <message>
            <source>{position} (demonstration)</source>
            <translation>{position} (dane demonstracyjne)</translation>
        </message>
        <message>
            <source>no degaussing; circuits near the binnacle on, as at sea</source>
            <translation>brak urządzenia demagnetyzującego; obwody przy kompasie włączone jak w morzu</translation>
        </message>
        <message>
            <source>Upright, holds empty, derricks stowed: cargo and heel may change the deviation.</source>
            <translation>Statek na równej stępce, ładownie puste, bomy złożone: ładunek i przechył mogą zmienić dewiację.</translation>
        </message>
        <message>
            <source>Leading line, port approach (demo)</source>
            <translation>Nabieżnik na podejściu do portu (demo)</translation>
        </message>
        <message>
            <source>Second officer (demo)</source>
            <translation>II oficer (demo)</translation>
        </message>
        <message>
            <source>Leading line, port approach</source>
            <translation>Nabieżnik na podejściu do portu</translation>
        </message>
        <message>
            <source>{record} Demonstration data.</source>
            <translation>{record} Dane demonstracyjne.</translation>
        </message>
    </context>
    <context>
        <name>DeviationTableWidget</name>
        <message>
            <source>Deviation
(°, east +)</source>
            <translation>Dewiacja
(°, E +)</translation>
        </message>
    </context>
    <context>
        <name>Entries</name>
        <message>
            <source>deviation typed directly</source>
            <translation>wpisana wprost</translation>
        </message>
        <message>
            <source>leading line (transit)</source>
            <translation>nabieżnik</translation>
        </message>
        <message>
            <source>distant object</source>
            <translation>odległy obiekt</translation>
        </message>
        <message>
            <source>gyrocompass</source>
            <translation>żyrokompas</translation>
        </message>
        <message>
            <source>GNSS true heading</source>
            <translation>kurs rzeczywisty z GNSS</translation>
        </message>
        <message>
            <source>celestial bearing (sun, star)</source>
            <translation>namiar ciała niebieskiego (Słońce, gwiazda)</translation>
        </message>
        <message>
            <source>compass heading</source>
            <translation>kurs kompasowy</translation>
        </message>
        <message>
            <source>deviation</source>
            <translation>dewiacja</translation>
        </message>
        <message>
            <source>true bearing (chart)</source>
            <translation>namiar rzeczywisty (z mapy)</translation>
        </message>
        <message>
            <source>variation</source>
            <translation>deklinacja</translation>
        </message>
        <message>
            <source>compass bearing</source>
            <translation>namiar kompasowy</translation>
        </message>
        <message>
            <source>gyro heading</source>
            <translation>kurs żyrokompasowy</translation>
        </message>
        <message>
            <source>gyro error</source>
            <translation>poprawka żyrokompasu</translation>
        </message>
        <message>
            <source>true heading</source>
            <translation>kurs rzeczywisty</translation>
        </message>
        <message>
            <source>deflector readings</source>
            <translation>odczyty deflektora</translation>
        </message>
        <message>
            <source>body</source>
            <translation>ciało niebieskie</translation>
        </message>
        <message>
            <source>time (UTC)</source>
            <translation>czas (UTC)</translation>
        </message>
        <message>
            <source>position</source>
            <translation>pozycja</translation>
        </message>
        <message>
            <source>check this reading: {deviation:+.1f}° is {miss:.1f}° away from the {predicted:+.1f}° expected here</source>
            <translation>sprawdź ten odczyt: {deviation:+.1f}° różni się o {miss:.1f}° od oczekiwanych tu {predicted:+.1f}°</translation>
        </message>
        <message>
            <source>the readings scatter by {spread:.2f} ({percent:.1f} %); read again</source>
            <translation>rozrzut odczytów {spread:.2f} ({percent:.1f} %); odczytaj ponownie</translation>
        </message>
        <message>
            <source>amplitude {amplitude}</source>
            <translation>amplituda {amplitude}</translation>
        </message>
    </context>
    <context>
        <name>EntryEditor</name>
        <message>
            <source>063 or 063.5</source>
            <translation>063 lub 063,5</translation>
        </message>
        <message>
            <source>1.5E, -2, 1°30'W</source>
            <translation>1,5E; -2; 1°30'W</translation>
        </message>
        <message>
            <source>3.5E or -2</source>
            <translation>3,5E lub -2</translation>
        </message>
        <message>
            <source>0.4 low, 0.4H, +0.4</source>
            <translation>0,4 low; 0,4H; +0,4</translation>
        </message>
        <message>
            <source>41.2 41.5 41.3</source>
            <translation>41,2 41,5 41,3</translation>
        </message>
        <message>
            <source>now (F5)</source>
            <translation>teraz (F5)</translation>
        </message>
        <message>
            <source>no fresh heading from the feed</source>
            <translation>brak aktualnego kursu z łącza NMEA</translation>
        </message>
        <message>
            <source>gyro reads low → add</source>
            <translation>żyro zaniża → dodać</translation>
        </message>
        <message>
            <source>sun, Polaris or a star (celestial bearing)</source>
            <translation>Słońce, Gwiazda Polarna lub gwiazda (namiar ciała niebieskiego)</translation>
        </message>
        <message>
            <source>Compass &amp;heading:</source>
            <translation>&amp;Kurs kompasowy:</translation>
        </message>
        <message>
            <source>&amp;Deviation:</source>
            <translation>&amp;Dewiacja:</translation>
        </message>
        <message>
            <source>True &amp;bearing (chart):</source>
            <translation>Namiar &amp;rzeczywisty (mapa):</translation>
        </message>
        <message>
            <source>&amp;Variation:</source>
            <translation>Dek&amp;linacja:</translation>
        </message>
        <message>
            <source>Compass bea&amp;ring:</source>
            <translation>Namiar ko&amp;mpasowy:</translation>
        </message>
        <message>
            <source>&amp;Gyro heading:</source>
            <translation>Kurs ż&amp;yrokompasowy:</translation>
        </message>
        <message>
            <source>Gyro &amp;error:</source>
            <translation>&amp;Poprawka żyrokompasu:</translation>
        </message>
        <message>
            <source>&amp;True heading:</source>
            <translation>Kurs rzeczywis&amp;ty:</translation>
        </message>
        <message>
            <source>Deflector &amp;readings:</source>
            <translation>&amp;Odczyty deflektora:</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>Po&amp;zycja:</translation>
        </message>
        <message>
            <source>Time (&amp;UTC):</source>
            <translation>Czas (&amp;UTC):</translation>
        </message>
        <message>
            <source>Deviation &amp;from:</source>
            <translation>Źródło de&amp;wiacji:</translation>
        </message>
        <message>
            <source>Deviation (if known) &amp;from:</source>
            <translation>Źródło de&amp;wiacji (jeśli znana):</translation>
        </message>
        <message>
            <source>Bod&amp;y:</source>
            <translation>&amp;Ciało niebieskie:</translation>
        </message>
        <message>
            <source>gyro error: 0.4 low (or 0.4L, 0.4E, +0.4) is added to the gyro heading; 0.4 high (0.4H, 0.4W, -0.4) is subtracted</source>
            <translation>poprawka żyrokompasu: 0,4 low (lub 0,4L, 0,4E, +0,4) dodaje się do kursu żyrokompasowego; 0,4 high (0,4H, 0,4W, -0,4) odejmuje się</translation>
        </message>
        <message>
            <source>Use the model (Ctrl+M)</source>
            <translation>Z modelu (Ctrl+M)</translation>
        </message>
        <message>
            <source>{field} — several may be given, separated by spaces (optional)</source>
            <translation>{field} — można kilka, oddzielone spacjami (opcjonalnie)</translation>
        </message>
        <message>
            <source>{field} — several may be given, separated by spaces</source>
            <translation>{field} — można kilka, oddzielone spacjami</translation>
        </message>
        <message>
            <source>time of the observation, UTC (14:05, 14:05:30, 2026-12-14 14:05Z); a local time needs its zone (15:05+01:00). Empty: the time it is recorded. F5: the time now</source>
            <translation>czas obserwacji, UTC (14:05, 14:05:30, 2026-12-14 14:05Z); czas lokalny wymaga strefy (15:05+01:00). Puste: czas zapisu. F5: czas bieżący</translation>
        </message>
        <message>
            <source>where the ship is, as on the chart: 53°25.8'N 014°33.0'E or 53 25.8 N 14 33 E (optional; a celestial bearing needs it). F5: the feed's position</source>
            <translation>pozycja statku, jak na mapie: 53°25,8'N 014°33,0'E lub 53 25,8 N 14 33 E (opcjonalnie; potrzebna do namiaru ciała niebieskiego). F5: pozycja z łącza NMEA</translation>
        </message>
        <message>
            <source>the body whose compass bearing was taken; type to find a star</source>
            <translation>ciało niebieskie, na które wzięto namiar kompasowy; wpisz, aby znaleźć gwiazdę</translation>
        </message>
        <message>
            <source>{sentence} {heading} — F5 takes it</source>
            <translation>{sentence} {heading} — F5 wstawi</translation>
        </message>
        <message>
            <source>{example} (F5: the feed's)</source>
            <translation>{example} (F5: z łącza)</translation>
        </message>
        <message>
            <source>In the field: {advice}.</source>
            <translation>W polu: {advice}.</translation>
        </message>
        <message>
            <source>The model: {advice}.</source>
            <translation>Model: {advice}.</translation>
        </message>
        <message>
            <source>The model: {advice}. Ctrl+M puts it in.</source>
            <translation>Model: {advice}. Ctrl+M wstawi.</translation>
        </message>
        <message>
            <source>{value} (model) — Ctrl+M</source>
            <translation>{value} (model) — Ctrl+M</translation>
        </message>
        <message>
            <source>Deflector: mean of {n} readings {mean:.2f}, spread {spread:.2f}</source>
            <translation>Deflektor: średnia z {n} odczytów {mean:.2f}, rozrzut {spread:.2f}</translation>
        </message>
        <message>
            <source>for now, {when} (type the time of the bearing if it was earlier); {notes}</source>
            <translation>na chwilę obecną, {when} (wpisz czas namiaru, jeśli był wcześniej); {notes}</translation>
        </message>
    </context>
    <context>
        <name>EntryListPage</name>
        <message>
            <source>&amp;Add this heading</source>
            <translation>&amp;Dodaj ten kurs</translation>
        </message>
        <message>
            <source>&amp;Withdraw the selected reading</source>
            <translation>&amp;Wycofaj zaznaczony odczyt</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Nie zapisano: {reason}</translation>
        </message>
        <message>
            <source>Not withdrawn: {reason}</source>
            <translation>Nie wycofano: {reason}</translation>
        </message>
    </context>
    <context>
        <name>FeedDialog</name>
        <message>
            <source>{age:.1f} s ago</source>
            <translation>{age:.1f} s temu</translation>
        </message>
        <message>
            <source>{minutes:.0f} min ago</source>
            <translation>{minutes:.0f} min temu</translation>
        </message>
        <message>
            <source>Heading feed</source>
            <translation>Łącze NMEA</translation>
        </message>
        <message>
            <source>Off</source>
            <translation>Wyłączony</translation>
        </message>
        <message>
            <source>UDP (the bridge network)</source>
            <translation>UDP (sieć mostka)</translation>
        </message>
        <message>
            <source>Serial port</source>
            <translation>Port szeregowy</translation>
        </message>
        <message>
            <source>0.0.0.0 listens on every network; 239.192.0.x joins an IEC 61162-450 group</source>
            <translation>0.0.0.0 nasłuchuje we wszystkich sieciach; 239.192.0.x dołącza do grupy IEC 61162-450</translation>
        </message>
        <message>
            <source>&amp;Source:</source>
            <translation>Ź&amp;ródło:</translation>
        </message>
        <message>
            <source>UDP &amp;port:</source>
            <translation>&amp;Port UDP:</translation>
        </message>
        <message>
            <source>Listen on &amp;address:</source>
            <translation>&amp;Adres nasłuchu:</translation>
        </message>
        <message>
            <source>Serial p&amp;ort:</source>
            <translation>Port &amp;szeregowy:</translation>
        </message>
        <message>
            <source>&amp;Baud rate:</source>
            <translation>Prędkość (&amp;bod):</translation>
        </message>
        <message>
            <source>Coming in now</source>
            <translation>Odbierane teraz</translation>
        </message>
        <message>
            <source>True heading (gyro, satellite compass):</source>
            <translation>Kurs rzeczywisty (żyrokompas, kompas satelitarny):</translation>
        </message>
        <message>
            <source>Magnetic heading (transmitting compass):</source>
            <translation>Kurs magnetyczny (kompas transmisyjny):</translation>
        </message>
        <message>
            <source>Position:</source>
            <translation>Pozycja:</translation>
        </message>
        <message>
            <source>UTC:</source>
            <translation>UTC:</translation>
        </message>
        <message>
            <source>Status:</source>
            <translation>Stan:</translation>
        </message>
        <message>
            <source>Send the corrected heading (for an ECDIS or autopilot)</source>
            <translation>Wysyłanie poprawionego kursu (dla ECDIS lub autopilota)</translation>
        </message>
        <message>
            <source>Send a true heading (HDT, talker HC) computed from the magnetic compass's HDG through the card shown — for when the gyro fails</source>
            <translation>Wysyłaj kurs rzeczywisty (HDT, nadawca HC) obliczony z HDG kompasu magnetycznego według pokazanej tabeli dewiacji — na wypadek awarii żyrokompasu</translation>
        </message>
        <message>
            <source>To a&amp;ddress:</source>
            <translation>A&amp;dres odbiorcy:</translation>
        </message>
        <message>
            <source>UDP port to se&amp;nd to:</source>
            <translation>Port UDP &amp;wysyłania:</translation>
        </message>
        <message>
            <source>Sending:</source>
            <translation>Wysyłanie:</translation>
        </message>
        <message>
            <source> — too old to use</source>
            <translation> — zbyt stare, nieużywane</translation>
        </message>
        <message>
            <source>; deviation {value}</source>
            <translation>; dewiacja {value}</translation>
        </message>
        <message>
            <source>; variation {value}</source>
            <translation>; deklinacja {value}</translation>
        </message>
        <message>
            <source>Give the serial port, like /dev/ttyUSB0 or COM3.</source>
            <translation>Podaj port szeregowy, np. /dev/ttyUSB0 lub COM3.</translation>
        </message>
        <message>
            <source>{address!r} is not an IP address; 0.0.0.0 listens on every network.</source>
            <translation>{address!r} nie jest adresem IP; 0.0.0.0 nasłuchuje we wszystkich sieciach.</translation>
        </message>
        <message>
            <source>{address!r} is not an IP address to send the heading to.</source>
            <translation>{address!r} nie jest adresem IP, na który można wysłać kurs.</translation>
        </message>
        <message>
            <source>Not kept in the log: {why}</source>
            <translation>Nie zapisano w dzienniku kompasu: {why}</translation>
        </message>
        <message>
            <source>card {number} of {date}</source>
            <translation>tabela nr {number} z {date}</translation>
        </message>
    </context>
    <context>
        <name>Figures</name>
        <message>
            <source>Compass heading (°)</source>
            <translation>Kurs kompasowy (°)</translation>
        </message>
        <message>
            <source>m_B (eq. 16)</source>
            <translation>m_B (wz. 16)</translation>
        </message>
        <message>
            <source>m_C (eq. 16)</source>
            <translation>m_C (wz. 16)</translation>
        </message>
        <message>
            <source>m_B, Monte Carlo</source>
            <translation>m_B, Monte Carlo</translation>
        </message>
        <message>
            <source>m_C, Monte Carlo</source>
            <translation>m_C, Monte Carlo</translation>
        </message>
        <message>
            <source>best {heading}</source>
            <translation>najlepszy {heading}</translation>
        </message>
        <message>
            <source>worst {heading}</source>
            <translation>najgorszy {heading}</translation>
        </message>
        <message>
            <source>Error of B and C (°)</source>
            <translation>Błąd B i C (°)</translation>
        </message>
        <message>
            <source>Accuracy of a single-heading update of B and C</source>
            <translation>Dokładność aktualizacji B i C na jednym kursie</translation>
        </message>
        <message>
            <source>M_δ = √(m_B² + m_C²) = {M:.2f}° (eq. 18).</source>
            <translation>M_δ = √(m_B² + m_C²) = {M:.2f}° (wz. 18).</translation>
        </message>
        <message>
            <source>Best compass heading for an update with these instruments: {best}; worst: {worst}.</source>
            <translation>Najlepszy kurs kompasowy do aktualizacji tymi przyrządami: {best}; najgorszy: {worst}.</translation>
        </message>
        <message>
            <source>On north and south B rests on the deflector (H_k, H, λ), C on the deviation; on east and west the other way round.</source>
            <translation>Na N i S dokładność B zależy od deflektora (H_k, H, λ), C — od dewiacji; na E i W odwrotnie.</translation>
        </message>
        <message>
            <source>The Monte Carlo check (eq. 8 solved for every trial) agrees with eq. (16) within {gap:.3f}°.</source>
            <translation>Sprawdzenie metodą Monte Carlo (wz. 8 rozwiązany dla każdej próby) zgadza się ze wz. (16) w granicach {gap:.3f}°.</translation>
        </message>
        <message>
            <source>residual</source>
            <translation>reszta</translation>
        </message>
        <message>
            <source>suspect</source>
            <translation>podejrzany</translation>
        </message>
        <message>
            <source>Observed − fitted (°)</source>
            <translation>Obserw. − dopas. (°)</translation>
        </message>
        <message>
            <source>Residuals of the swing</source>
            <translation>Reszty wyznaczenia dewiacji</translation>
        </message>
        <message numerus="yes">
            <source>σ = {sigma:.2f}° (%n degrees of freedom)</source>
            <translation>
                <numerusform>σ = {sigma:.2f}° (%n stopień swobody)</numerusform>
                <numerusform>σ = {sigma:.2f}° (%n stopnie swobody)</numerusform>
                <numerusform>σ = {sigma:.2f}° (%n stopni swobody)</numerusform>
            </translation>
        </message>
        <message>
            <source>no redundancy</source>
            <translation>brak nadmiarowych obserwacji</translation>
        </message>
    </context>
    <context>
        <name>FinishPage</name>
        <message>
            <source>anything worth keeping (weather, draught, cargo)</source>
            <translation>wszystko, co warto zapisać (pogoda, zanurzenie, ładunek)</translation>
        </message>
        <message>
            <source>&amp;Notes:</source>
            <translation>&amp;Notatki:</translation>
        </message>
        <message>
            <source>Valid until &lt;b&gt;{date}&lt;/b&gt;.</source>
            <translation>Ważna do &lt;b&gt;{date}&lt;/b&gt;.</translation>
        </message>
    </context>
    <context>
        <name>Flow</name>
        <message>
            <source>{variation:.1f}°{side} from {model} ± {sigma:.1f}°; the chart's value overrides it</source>
            <translation>{variation:.1f}°{side} wg {model} ± {sigma:.1f}°; wartość z mapy ma pierwszeństwo</translation>
        </message>
        <message>
            <source>H here {h} nT ({model})</source>
            <translation>H tutaj {h} nT ({model})</translation>
        </message>
        <message>
            <source>{field}: give the name (it goes on the card)</source>
            <translation>{field}: podaj nazwisko (trafia do tabeli)</translation>
        </message>
        <message>
            <source>the card is stored, but no backup could be made: {error}</source>
            <translation>tabela zapisana, ale nie udało się utworzyć kopii zapasowej: {error}</translation>
        </message>
        <message>
            <source>these readings put the ship on magnetic {magnetic:05.1f}°, not {step:03.0f}°</source>
            <translation>według tych odczytów statek jest na KM {magnetic:05.1f}°, nie {step:03.0f}°</translation>
        </message>
        <message>
            <source>{field}: {where}; steady the ship on magnetic {step:03.0f}° ({name})</source>
            <translation>{field}: {where}; ustaw statek na KM {step:03.0f}° ({name})</translation>
        </message>
        <message>
            <source>Before swinging: {item}</source>
            <translation>Przed wyznaczeniem dewiacji: {item}</translation>
        </message>
        <message>
            <source>Set the corrector as asked, record its position, then press “Corrector set — next step”</source>
            <translation>Ustaw korektor zgodnie z poleceniem, zapisz jego położenie i naciśnij „Korektor ustawiony — następny krok”</translation>
        </message>
        <message>
            <source>Airy's sequence: observe on magnetic {heading:03.0f}° ({name}) next, or skip the rest</source>
            <translation>Sekwencja Airy'ego: następna obserwacja na KM {heading:03.0f}° ({name}) lub pomiń resztę</translation>
        </message>
        <message numerus="yes">
            <source>The residual swing needs deviations on %n more heading(s) (at least eight, any headings)</source>
            <translation>
                <numerusform>Do dewiacji resztkowej potrzeba dewiacji na jeszcze %n kursie (co najmniej osiem, dowolne kursy)</numerusform>
                <numerusform>Do dewiacji resztkowej potrzeba dewiacji na jeszcze %n kursach (co najmniej osiem, dowolne kursy)</numerusform>
                <numerusform>Do dewiacji resztkowej potrzeba dewiacji na jeszcze %n kursach (co najmniej osiem, dowolne kursy)</numerusform>
            </translation>
        </message>
        <message>
            <source>Residual swing on {headings} headings, σ {sigma:.2f}°</source>
            <translation>Dewiacja resztkowa wyznaczona na {headings} kursach, σ {sigma:.2f}°</translation>
        </message>
        <message>
            <source>Residual swing on {headings} headings</source>
            <translation>Dewiacja resztkowa wyznaczona na {headings} kursach</translation>
        </message>
        <message numerus="yes">
            <source>; Airy's sequence in %n steps</source>
            <translation>
                <numerusform>; sekwencja Airy'ego w %n kroku</numerusform>
                <numerusform>; sekwencja Airy'ego w %n krokach</numerusform>
                <numerusform>; sekwencja Airy'ego w %n krokach</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>; %n suspect reading(s)</source>
            <translation>
                <numerusform>; %n podejrzany odczyt</numerusform>
                <numerusform>; %n podejrzane odczyty</numerusform>
                <numerusform>; %n podejrzanych odczytów</numerusform>
            </translation>
        </message>
        <message>
            <source>; residual deviation up to {largest:+.1f}°, beyond the tolerance</source>
            <translation>; dewiacja resztkowa do {largest:+.1f}°, poza tolerancją</translation>
        </message>
        <message>
            <source>; λ {lam:.4f} carried over from the card of {issued} (no deflector readings)</source>
            <translation>; λ {lam:.4f} przeniesiony z tabeli z {issued} (brak odczytów deflektora)</translation>
        </message>
        <message>
            <source>; no λ (the deflector was not read): single-heading updates need it, determine it with the deflector</source>
            <translation>; brak λ (deflektor nie był odczytywany): potrzebny do aktualizacji na jednym kursie, wyznacz go deflektorem</translation>
        </message>
        <message>
            <source>this compass has no card yet: λ is stored on the card, so start with a full compensation</source>
            <translation>ten kompas nie ma jeszcze tabeli dewiacji: λ jest zapisany w tabeli, więc zacznij od pełnej kompensacji</translation>
        </message>
        <message>
            <source>check this reading: {reading:.1f} is {percent:.0f} % from the {expected:.1f} the card expects</source>
            <translation>sprawdź ten odczyt: {reading:.1f} różni się o {percent:.0f} % od oczekiwanego wg tabeli {expected:.1f}</translation>
        </message>
        <message>
            <source>Shore readings: read the deflector ashore, away from iron, and enter it</source>
            <translation>Odczyty na lądzie: odczytaj deflektor na lądzie, z dala od żelaza, i wprowadź wynik</translation>
        </message>
        <message numerus="yes">
            <source>Readings aboard on %n more heading(s) are needed (eight in all, spread round the compass)</source>
            <translation>
                <numerusform>Potrzebne odczyty na statku na jeszcze %n kursie (razem osiem, wokół całej róży)</numerusform>
                <numerusform>Potrzebne odczyty na statku na jeszcze %n kursach (razem osiem, wokół całej róży)</numerusform>
                <numerusform>Potrzebne odczyty na statku na jeszcze %n kursach (razem osiem, wokół całej róży)</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n reading(s) without a deviation were left out: λ comes from the {observed} with their deviations</source>
            <translation>
                <numerusform>%n odczyt bez dewiacji pominięto: λ wyznaczono z {observed} odczytów z dewiacją</numerusform>
                <numerusform>%n odczyty bez dewiacji pominięto: λ wyznaczono z {observed} odczytów z dewiacją</numerusform>
                <numerusform>%n odczytów bez dewiacji pominięto: λ wyznaczono z {observed} odczytów z dewiacją</numerusform>
            </translation>
        </message>
        <message>
            <source>the deviations observed depart from the card by up to {miss:.1f}° near {heading:03.0f}°: the card may be out of date (λ does not depend on it; a single-heading update or a swing will show it)</source>
            <translation>obserwowana dewiacja odbiega od tabeli do {miss:.1f}° w pobliżu {heading:03.0f}°: tabela może być nieaktualna (λ od niej nie zależy; pokaże to aktualizacja na jednym kursie lub wyznaczenie dewiacji)</translation>
        </message>
        <message>
            <source>λ determined with the deflector on {headings} headings: {lam:.4f}{std} (by the simplified formula {simplified:.4f}); coefficients of card {number} of {issued}.</source>
            <translation>λ wyznaczony deflektorem na {headings} kursach: {lam:.4f}{std} (wg wzoru uproszczonego {simplified:.4f}); współczynniki tabeli {number} z {issued}.</translation>
        </message>
        <message>
            <source> λ is not known to 0.8 %: not good enough for single-heading updates.</source>
            <translation> λ wyznaczony z błędem ponad 0,8 %: za mało do aktualizacji na jednym kursie.</translation>
        </message>
        <message>
            <source>this compass has no card yet: a single-heading update restores a card's B and C, so start with a full compensation</source>
            <translation>ten kompas nie ma jeszcze tabeli dewiacji: aktualizacja na jednym kursie przywraca B i C tabeli, więc zacznij od pełnej kompensacji</translation>
        </message>
        <message>
            <source>the card has no λ: determine it with the deflector first (λ from the deflector)</source>
            <translation>tabela nie ma λ: najpierw wyznacz go deflektorem (λ z deflektora)</translation>
        </message>
        <message>
            <source>Say whether the correctors were moved</source>
            <translation>Podaj, czy korektory były przestawiane</translation>
        </message>
        <message>
            <source>{record} Updated on one heading from card {number} of {issued}</source>
            <translation>{record} Zaktualizowana na jednym kursie z tabeli {number} z {issued}</translation>
        </message>
        <message>
            <source>; validity extended.</source>
            <translation>; ważność przedłużona.</translation>
        </message>
        <message>
            <source>; valid until {date} as the card it updates.</source>
            <translation>; ważna do {date}, jak aktualizowana tabela.</translation>
        </message>
    </context>
    <context>
        <name>FlowPage</name>
        <message>
            <source>the position typed</source>
            <translation>wpisana pozycja</translation>
        </message>
        <message>
            <source>the survey's position</source>
            <translation>pozycja prac dewiacyjnych</translation>
        </message>
        <message>
            <source>the last observation's position</source>
            <translation>pozycja ostatniej obserwacji</translation>
        </message>
        <message>
            <source>the feed's position</source>
            <translation>pozycja z łącza NMEA</translation>
        </message>
        <message>
            <source>{h}, at {where}: a sanity check of the shore reading</source>
            <translation>{h}, {where}: do sprawdzenia odczytu na lądzie</translation>
        </message>
        <message>
            <source>⚠ Not saved: {reason}. What you typed stays here and is saved as soon as the log can be written.</source>
            <translation>⚠ Nie zapisano: {reason}. Wpisane dane zostają tutaj i zostaną zapisane, gdy tylko dziennik będzie dostępny do zapisu.</translation>
        </message>
        <message>
            <source>&amp;Place:</source>
            <translation>&amp;Miejsce:</translation>
        </message>
    </context>
    <context>
        <name>FlowWizard</name>
        <message>
            <source>Cannot resume</source>
            <translation>Nie można wznowić</translation>
        </message>
        <message>
            <source>Unfinished survey</source>
            <translation>Niedokończone prace</translation>
        </message>
        <message numerus="yes">
            <source>An unfinished survey of {date} was found (%n observation(s) recorded).</source>
            <translation>
                <numerusform>Znaleziono niedokończone prace dewiacyjne z {date} (zapisano %n obserwację).</numerusform>
                <numerusform>Znaleziono niedokończone prace dewiacyjne z {date} (zapisano %n obserwacje).</numerusform>
                <numerusform>Znaleziono niedokończone prace dewiacyjne z {date} (zapisano %n obserwacji).</numerusform>
            </translation>
        </message>
        <message>
            <source>Resume it where you were, or start anew (the unfinished one is kept in the log, marked abandoned)?</source>
            <translation>Wznowić od miejsca, w którym przerwano, czy zacząć od nowa (niedokończone prace zostaną w dzienniku z oznaczeniem „porzucone”)?</translation>
        </message>
        <message>
            <source>&amp;Resume</source>
            <translation>&amp;Wznów</translation>
        </message>
        <message>
            <source>Start &amp;anew</source>
            <translation>Zacznij od &amp;nowa</translation>
        </message>
        <message>
            <source>Cannot start</source>
            <translation>Nie można rozpocząć</translation>
        </message>
        <message>
            <source>Close the wizard?</source>
            <translation>Zamknąć kreator?</translation>
        </message>
        <message>
            <source>What you entered is kept: every field and every reading is already in the log, and the survey can be resumed where you are (open the same procedure again and choose Resume).</source>
            <translation>Wpisane dane są zachowane: każde pole i każdy odczyt są już w dzienniku, a prace można wznowić od tego miejsca (otwórz tę samą procedurę ponownie i wybierz „Wznów”).</translation>
        </message>
        <message>
            <source>&amp;Close the wizard</source>
            <translation>&amp;Zamknij kreator</translation>
        </message>
        <message>
            <source>&amp;Keep working</source>
            <translation>&amp;Pracuj dalej</translation>
        </message>
    </context>
    <context>
        <name>FullWizard</name>
        <message>
            <source>fore-and-aft magnets (B)</source>
            <translation>magnesy wzdłużne (B)</translation>
        </message>
        <message>
            <source>athwartship magnets (C)</source>
            <translation>magnesy poprzeczne (C)</translation>
        </message>
        <message>
            <source>spheres (D)</source>
            <translation>kule kompensacyjne (D)</translation>
        </message>
        <message>
            <source>Residual swing</source>
            <translation>Dewiacja resztkowa</translation>
        </message>
        <message>
            <source>The deviation on at least eight headings — any headings, more is better — with the deflector's readings if you have them.</source>
            <translation>Dewiacja na co najmniej ośmiu kursach — dowolnych, im więcej, tym lepiej — z odczytami deflektora, jeśli są.</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Kurs kompasowy (°)</translation>
        </message>
        <message>
            <source>Deviation (°)</source>
            <translation>Dewiacja (°)</translation>
        </message>
        <message>
            <source>From</source>
            <translation>Źródło</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Odczyty deflektora</translation>
        </message>
        <message>
            <source>Note</source>
            <translation>Uwaga</translation>
        </message>
        <message numerus="yes">
            <source>%n heading(s) (at least {needed})</source>
            <translation>
                <numerusform>%n kurs (co najmniej {needed})</numerusform>
                <numerusform>%n kursy (co najmniej {needed})</numerusform>
                <numerusform>%n kursów (co najmniej {needed})</numerusform>
            </translation>
        </message>
        <message>
            <source>Full compensation — {compass}</source>
            <translation>Pełna kompensacja — {compass}</translation>
        </message>
        <message>
            <source>The deflector ashore (optional)</source>
            <translation>Deflektor na lądzie (opcjonalnie)</translation>
        </message>
        <message>
            <source>For λ: read the deflector ashore, away from iron; then read it aboard with each heading of the swing. Leave empty to skip.</source>
            <translation>Dla λ: odczytaj deflektor na lądzie, z dala od żelaza; potem na statku na każdym kursie. Zostaw puste, aby pominąć.</translation>
        </message>
    </context>
    <context>
        <name>Geomag</name>
        <message>
            <source>{years:.1f} years</source>
            <translation>{years:.1f} roku</translation>
        </message>
        <message numerus="yes">
            <source>%n day(s)</source>
            <translation>
                <numerusform>%n dzień</numerusform>
                <numerusform>%n dni</numerusform>
                <numerusform>%n dni</numerusform>
            </translation>
        </message>
        <message>
            <source>H is {h:.0f} nT, under {limit:.0f} nT: the blackout zone around the magnetic pole; the compass is unreliable here; the model's declination is not to be trusted</source>
            <translation>H = {h:.0f} nT, poniżej {limit:.0f} nT: strefa niewiarygodności (blackout) wokół bieguna magnetycznego; kompas jest tu zawodny, deklinacji z modelu nie można ufać</translation>
        </message>
        <message>
            <source>H is {h:.0f} nT, under {limit:.0f} nT: the caution zone around the magnetic pole; the compass is sluggish and the model's declination uncertain (± {sigma:.1f}°); check it against observations</source>
            <translation>H = {h:.0f} nT, poniżej {limit:.0f} nT: strefa ostrożności (caution) wokół bieguna magnetycznego; kompas jest ospały, a deklinacja z modelu niepewna (± {sigma:.1f}°); sprawdzaj ją obserwacjami</translation>
        </message>
        <message>
            <source>{year:.2f} is {span} before {model} begins (it is valid {start:.1f}–{end:.1f}): its change with time is run backwards and the values may be off by degrees; take the variation from a chart or a model of that date</source>
            <translation>{year:.2f} to {span} przed początkiem {model} (model obowiązuje {start:.1f}–{end:.1f}): jego zmiana w czasie jest cofnięta wstecz i wartości mogą się mylić o stopnie; weź deklinację z mapy lub z modelu na tę datę</translation>
        </message>
        <message>
            <source>{year:.2f} is {span} after {model} ends (it is valid {start:.1f}–{end:.1f}): its change with time is extrapolated and the error grows every year; use the model that replaces it</source>
            <translation>{year:.2f} to {span} po końcu {model} (model obowiązuje {start:.1f}–{end:.1f}): jego zmiana w czasie jest ekstrapolowana, a błąd rośnie z każdym rokiem; użyj modelu, który go zastąpił</translation>
        </message>
    </context>
    <context>
        <name>GraphicsScene</name>
        <message>
            <source>Export...</source>
            <translation>Eksport...</translation>
        </message>
    </context>
    <context>
        <name>HeadingFeed</name>
        <message>
            <source>heading feed off</source>
            <translation>łącze NMEA wyłączone</translation>
        </message>
        <message>
            <source>cannot listen: {address} port {port} is not an address and port</source>
            <translation>nie można nasłuchiwać: {address}, port {port} to nie jest poprawny adres i port</translation>
        </message>
        <message>
            <source>cannot listen on UDP {port}: {why}</source>
            <translation>nie można nasłuchiwać na UDP {port}: {why}</translation>
        </message>
        <message>
            <source>cannot join the multicast group {group}: {why}</source>
            <translation>nie można dołączyć do grupy multicast {group}: {why}</translation>
        </message>
        <message>
            <source>serial {port} at {baud} baud</source>
            <translation>port szeregowy {port}, {baud} bodów</translation>
        </message>
        <message>
            <source>{sentence} (computed, not used)</source>
            <translation>{sentence} (obliczony, nieużywany)</translation>
        </message>
        <message>
            <source>listening on {source}</source>
            <translation>nasłuch: {source}</translation>
        </message>
        <message>
            <source>receiving {sentences} on {source}</source>
            <translation>odbierane {sentences} ({source})</translation>
        </message>
        <message>
            <source>{why} — {sentence} from {origin}</source>
            <translation>{why} — {sentence} z {origin}</translation>
        </message>
        <message>
            <source>no data for {seconds:.0f} s on {source}</source>
            <translation>brak danych od {seconds:.0f} s ({source})</translation>
        </message>
        <message>
            <source>cannot open the serial port {port}: {why}</source>
            <translation>nie można otworzyć portu szeregowego {port}: {why}</translation>
        </message>
        <message>
            <source>the serial port {port} failed: {why}</source>
            <translation>awaria portu szeregowego {port}: {why}</translation>
        </message>
    </context>
    <context>
        <name>HeadingSender</name>
        <message>
            <source>cannot send: {address!r} is not an IP address</source>
            <translation>nie można wysyłać: {address!r} nie jest adresem IP</translation>
        </message>
        <message>
            <source>sending HDT to {address}:{port}, from HDG through the card</source>
            <translation>wysyłanie HDT na {address}:{port}, z HDG według tabeli dewiacji</translation>
        </message>
        <message>
            <source>not sending</source>
            <translation>wysyłanie wyłączone</translation>
        </message>
        <message>
            <source>not sending: no card is shown in the window (select the compass's card)</source>
            <translation>nie wysyła: w oknie nie pokazano tabeli dewiacji (wybierz tabelę kompasu)</translation>
        </message>
        <message>
            <source>not sending: {reason}</source>
            <translation>nie wysyła: {reason}</translation>
        </message>
        <message>
            <source>sent {sentence} (card: {card})</source>
            <translation>wysłano {sentence} (tabela: {card})</translation>
        </message>
        <message>
            <source>the card shown</source>
            <translation>pokazana w oknie</translation>
        </message>
    </context>
    <context>
        <name>HistoryView</name>
        <message>
            <source>Issued</source>
            <translation>Wydana</translation>
        </message>
        <message>
            <source>Card</source>
            <translation>Tabela</translation>
        </message>
        <message>
            <source>Moved since the card before</source>
            <translation>Zmiana od poprzedniej tabeli</translation>
        </message>
        <message numerus="yes">
            <source>The compass error book on {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° from %n check(s) (the stars on the plot: its estimate at each check since the card).</source>
            <translation>
                <numerusform>Rejestr poprawek kompasu na {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° z %n kontroli (gwiazdki na wykresie: jego oszacowanie przy każdej kontroli od wydania tabeli).</numerusform>
                <numerusform>Rejestr poprawek kompasu na {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° z %n kontroli (gwiazdki na wykresie: jego oszacowanie przy każdej kontroli od wydania tabeli).</numerusform>
                <numerusform>Rejestr poprawek kompasu na {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° z %n kontroli (gwiazdki na wykresie: jego oszacowanie przy każdej kontroli od wydania tabeli).</numerusform>
            </translation>
        </message>
        <message>
            <source>No cards yet for this compass.</source>
            <translation>Ten kompas nie ma jeszcze tabel dewiacji.</translation>
        </message>
        <message>
            <source>full compensation</source>
            <translation>pełna kompensacja</translation>
        </message>
        <message>
            <source>single-heading update</source>
            <translation>aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>λ</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>import</translation>
        </message>
        <message numerus="yes">
            <source>%n card(s) since {first}.</source>
            <translation>
                <numerusform>%n tabela od {first}.</numerusform>
                <numerusform>%n tabele od {first}.</numerusform>
                <numerusform>%n tabel od {first}.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>The card in force is %n day(s) old (limit {limit}).</source>
            <translation>
                <numerusform>Obowiązująca tabela ma %n dzień (limit {limit}).</numerusform>
                <numerusform>Obowiązująca tabela ma %n dni (limit {limit}).</numerusform>
                <numerusform>Obowiązująca tabela ma %n dni (limit {limit}).</numerusform>
            </translation>
        </message>
        <message>
            <source>⚠ The card is old: check B and C with a single-heading update, or swing the ship.</source>
            <translation>⚠ Tabela jest stara: sprawdź B i C aktualizacją na jednym kursie lub wyznacz dewiację na ośmiu kursach.</translation>
        </message>
        <message>
            <source>{names} and {last}</source>
            <translation>{names} i {last}</translation>
        </message>
        <message>
            <source>⚠ On {date} {names} had moved beyond the tolerance.</source>
            <translation>⚠ W dniu {date} poza tolerancją: {names}.</translation>
        </message>
    </context>
    <context>
        <name>InputError</name>
        <message>
            <source>expected a number, got {value!r}</source>
            <translation>oczekiwano liczby, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>must be a number ≥ 0, got {value!r}</source>
            <translation>musi być liczbą ≥ 0, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>the number of trials must be an integer ≥ 2, got {value!r}</source>
            <translation>liczba prób musi być całkowita ≥ 2, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>045, 45, 045.5 or 045°30'</source>
            <translation>045; 45; 045,5 lub 045°30'</translation>
        </message>
        <message>
            <source>3.5, -1.2, 3.5E, 1.2 W or 1°30'W</source>
            <translation>3,5; -1,2; 3,5E; 1,2 W lub 1°30'W</translation>
        </message>
        <message>
            <source>0.4 low, 0.4L, 0.4 high, 0.4H, +0.4, -0.4, 0.4E or 0.4W</source>
            <translation>0,4 low; 0,4L; 0,4 high; 0,4H; +0,4; -0,4; 0,4E lub 0,4W</translation>
        </message>
        <message>
            <source>is empty; write it like {example}</source>
            <translation>puste; wpisz np. {example}</translation>
        </message>
        <message>
            <source>cannot read {text!r}; write it like {example}</source>
            <translation>nie można odczytać {text!r}; wpisz np. {example}</translation>
        </message>
        <message>
            <source>expected a number like {example}, got {value!r}</source>
            <translation>oczekiwano liczby, np. {example}; otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{value} is not a number; write it like {example}</source>
            <translation>{value} nie jest liczbą; wpisz np. {example}</translation>
        </message>
        <message>
            <source>{text!r} has both a sign and {letters}; give one of them, like {example}</source>
            <translation>{text!r} ma zarówno znak, jak i {letters}; podaj jedno z nich, np. {example}</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±{limit:g}°; check the reading</source>
            <translation>{value:g}° przekracza ±{limit:g}°; sprawdź odczyt</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±{limit:g}°: a gyro this far off is not settled; check the reading (write it like {example})</source>
            <translation>{value:g}° przekracza ±{limit:g}°: żyrokompas z taką poprawką nie ustalił się; sprawdź odczyt (wpisz np. {example})</translation>
        </message>
        <message>
            <source>{value:g}° is outside 0–360; write it like {example}</source>
            <translation>{value:g}° jest poza zakresem 0–360; wpisz np. {example}</translation>
        </message>
        <message>
            <source>must be positive: no reading is without error</source>
            <translation>musi być dodatni: żaden odczyt nie jest bez błędu</translation>
        </message>
        <message>
            <source>λ = {value!r} is not a shielding coefficient (0 &lt; λ &lt; 2)</source>
            <translation>λ = {value!r} nie jest współczynnikiem ekranowania (0 &lt; λ &lt; 2)</translation>
        </message>
        <message>
            <source>must be a positive number of degrees, got {value!r}</source>
            <translation>musi być dodatnią liczbą stopni, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>a deviation of {deviation:+.1f}° on {heading} is more than the card's A, D, E allow any settled compass: check its sign</source>
            <translation>dewiacja {deviation:+.1f}° na KK {heading} jest większa, niż A, D, E tabeli pozwalają ustalonemu kompasowi: sprawdź jej znak</translation>
        </message>
        <message>
            <source>deflector readings are positive</source>
            <translation>odczyty deflektora są dodatnie</translation>
        </message>
        <message>
            <source>no checks to use: every check is excluded or there are none</source>
            <translation>brak kontroli do użycia: wszystkie są wyłączone albo ich nie ma</translation>
        </message>
        <message>
            <source>{count} check(s) on {headings} cannot separate B and C: a deviation check on another heading is needed</source>
            <translation>kontrole na KK {headings} (liczba: {count}) nie rozdzielają B i C: potrzebna jest kontrola dewiacji na innym kursie</translation>
        </message>
        <message>
            <source>{count} check(s) between {low} and {high} cannot separate B and C: a deviation check on another heading is needed</source>
            <translation>kontrole na KK od {low} do {high} (liczba: {count}) nie rozdzielają B i C: potrzebna jest kontrola dewiacji na innym kursie</translation>
        </message>
        <message>
            <source>these checks give B = {B:+.1f}°, C = {C:+.1f}°, more than any settled compass could have; check the deviations' signs (easterly positive), the headings and the deflector readings</source>
            <translation>te kontrole dają B = {B:+.1f}°, C = {C:+.1f}°, więcej niż może mieć ustalony kompas; sprawdź znaki dewiacji (wschodnia dodatnia), kursy i odczyty deflektora</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: its stored table is incomplete</source>
            <translation>tabela dewiacji jest uszkodzona w dzienniku kompasu: zapisana tabela jest niepełna</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: its stored table is incomplete</source>
            <translation>{what}: uszkodzona w dzienniku kompasu: zapisana tabela jest niepełna</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: its coefficients describe no compass</source>
            <translation>tabela dewiacji jest uszkodzona w dzienniku kompasu: jej współczynniki nie opisują żadnego kompasu</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: its coefficients describe no compass</source>
            <translation>{what}: uszkodzona w dzienniku kompasu: jej współczynniki nie opisują żadnego kompasu</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: on compass heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>tabela dewiacji jest uszkodzona w dzienniku kompasu: na KK {heading:03.0f}° jej współczynniki dają {now:+.2f}°, a wydano ją z {sealed:+.2f}°. Nie jest pokazywana ani drukowana; przywróć kopię zapasową (Plik → Przywróć z kopii zapasowej) lub zaimportuj tabelę ponownie</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: on compass heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>{what}: uszkodzona w dzienniku kompasu: na KK {heading:03.0f}° jej współczynniki dają {now:+.2f}°, a wydano ją z {sealed:+.2f}°. Nie jest pokazywana ani drukowana; przywróć kopię zapasową (Plik → Przywróć z kopii zapasowej) lub zaimportuj tabelę ponownie</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: on magnetic heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>tabela dewiacji jest uszkodzona w dzienniku kompasu: na KM {heading:03.0f}° jej współczynniki dają {now:+.2f}°, a wydano ją z {sealed:+.2f}°. Nie jest pokazywana ani drukowana; przywróć kopię zapasową (Plik → Przywróć z kopii zapasowej) lub zaimportuj tabelę ponownie</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: on magnetic heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>{what}: uszkodzona w dzienniku kompasu: na KM {heading:03.0f}° jej współczynniki dają {now:+.2f}°, a wydano ją z {sealed:+.2f}°. Nie jest pokazywana ani drukowana; przywróć kopię zapasową (Plik → Przywróć z kopii zapasowej) lub zaimportuj tabelę ponownie</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: {damage}. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>tabela dewiacji jest uszkodzona w dzienniku kompasu: {damage}. Nie jest pokazywana ani drukowana; przywróć kopię zapasową (Plik → Przywróć z kopii zapasowej) lub zaimportuj tabelę ponownie</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: {damage}. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>{what}: uszkodzona w dzienniku kompasu: {damage}. Nie jest pokazywana ani drukowana; przywróć kopię zapasową (Plik → Przywróć z kopii zapasowej) lub zaimportuj tabelę ponownie</translation>
        </message>
        <message>
            <source>they give no finite deviation table</source>
            <translation>nie dają skończonej tabeli dewiacji</translation>
        </message>
        <message>
            <source>{date} is not a date a card can have (1900–2100)</source>
            <translation>{date} nie jest dopuszczalną datą tabeli dewiacji (1900–2100)</translation>
        </message>
        <message>
            <source>expected the name of a body, got {name!r}; accepted: {bodies} (any case; ephem's spellings too)</source>
            <translation>oczekiwano nazwy ciała niebieskiego, otrzymano {name!r}; dopuszczalne: {bodies} (dowolna wielkość liter; także pisownia ephem)</translation>
        </message>
        <message>
            <source>{name!r} is not a body this program knows; accepted: {bodies} (any case; ephem's spellings too)</source>
            <translation>{name!r} to ciało niebieskie nieznane programowi; dopuszczalne: {bodies} (dowolna wielkość liter; także pisownia ephem)</translation>
        </message>
        <message>
            <source>expected a date and time in UTC, got {value!r}</source>
            <translation>oczekiwano daty i czasu UTC, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{time} has no zone; give the time in UTC</source>
            <translation>{time} nie ma strefy; podaj czas UTC</translation>
        </message>
        <message>
            <source>{time} is outside 1900–2100</source>
            <translation>{time} jest poza 1900–2100</translation>
        </message>
        <message>
            <source>expected a Position, got {value!r}</source>
            <translation>oczekiwano pozycji (Position), otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{value:g}° is at a geographic pole, where every direction is south or north: there is no true azimuth to take</source>
            <translation>{value:g}° to biegun geograficzny, gdzie każdy kierunek to południe lub północ: nie ma azymutu rzeczywistego</translation>
        </message>
        <message>
            <source>the sun is below the horizon from {position} at {time} (its centre at {altitude:.1f}°; a bearing needs it above {limit:g}°): check the time (UTC, not the ship's time), the date, the position and the body</source>
            <translation>Słońce jest pod horyzontem w {position} o {time} (środek na wysokości {altitude:.1f}°; namiar wymaga więcej niż {limit:g}°): sprawdź czas (UTC, nie okrętowy), datę, pozycję i ciało niebieskie</translation>
        </message>
        <message>
            <source>{body} is below the horizon from {position} at {time} (its centre at {altitude:.1f}°; a bearing needs it above {limit:g}°): check the time (UTC, not the ship's time), the date, the position and the body</source>
            <translation>{body} jest pod horyzontem w {position} o {time} (środek na wysokości {altitude:.1f}°; namiar wymaga więcej niż {limit:g}°): sprawdź czas (UTC, nie okrętowy), datę, pozycję i ciało niebieskie</translation>
        </message>
        <message>
            <source>expected a finite number, got {value!r}</source>
            <translation>oczekiwano liczby skończonej, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>expected a BodyAzimuth, got {value!r}</source>
            <translation>oczekiwano azymutu ciała (BodyAzimuth), otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{value:g}° is outside 0–360</source>
            <translation>{value:g}° jest poza 0–360</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±180°</source>
            <translation>{value:g}° przekracza ±180°</translation>
        </message>
        <message>
            <source>{bearing:g}° against a true azimuth of {azimuth:.1f}° gives a deviation of {deviation:+.1f}°, which no compass has; check the bearing, the body, the time and the sign of the variation</source>
            <translation>{bearing:g}° przy azymucie rzeczywistym {azimuth:.1f}° daje dewiację {deviation:+.1f}°, jakiej nie ma żaden kompas; sprawdź namiar, ciało niebieskie, czas i znak deklinacji</translation>
        </message>
        <message>
            <source>coefficient must be a finite number, got {value!r}</source>
            <translation>współczynnik musi być liczbą skończoną; otrzymano {value!r}</translation>
        </message>
        <message>
            <source>the classical formulas need exactly eight deviations</source>
            <translation>wzory klasyczne wymagają dokładnie ośmiu dewiacji</translation>
        </message>
        <message>
            <source>λ = 1 + (a + e)/2 and H must be positive</source>
            <translation>λ = 1 + (a + e)/2 i H muszą być dodatnie</translation>
        </message>
        <message>
            <source>give exactly one of the compass, magnetic or true heading</source>
            <translation>podaj dokładnie jeden kurs: kompasowy, magnetyczny lub rzeczywisty</translation>
        </message>
        <message>
            <source>must be a finite angle within ±180°</source>
            <translation>musi być skończonym kątem w zakresie ±180°</translation>
        </message>
        <message>
            <source>{date} is outside 1900–2100</source>
            <translation>{date} jest poza 1900–2100</translation>
        </message>
        <message>
            <source>expected a date like 2026-12-14, got {value!r}</source>
            <translation>oczekiwano daty w postaci 2026-12-14, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>expected a date, a time or a decimal year like 2026.95, got {value!r}</source>
            <translation>oczekiwano daty, czasu lub roku dziesiętnego w postaci 2026,95, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{value!r} is not a decimal year in 1900–2100, like 2026.95</source>
            <translation>{value!r} nie jest rokiem dziesiętnym z lat 1900–2100 w postaci 2026,95</translation>
        </message>
        <message>
            <source>expected a height in km like 0.0, got {value!r}</source>
            <translation>oczekiwano wysokości w km w postaci 0,0, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{value!r} km is outside the model's heights, −1 km to 850 km above the ellipsoid; a ship is at 0</source>
            <translation>{value!r} km jest poza wysokościami modelu, od −1 do 850 km nad elipsoidą; statek jest na 0</translation>
        </message>
        <message>
            <source>{value:g}° is not a deviation coefficient (they lie within ±{limit:g}°); write degrees, like 2.5</source>
            <translation>{value:g}° nie jest współczynnikiem dewiacji (mieszczą się w ±{limit:g}°); wpisz stopnie, np. 2,5</translation>
        </message>
        <message>
            <source>λ must be positive, got {value:g}</source>
            <translation>λ musi być dodatni; otrzymano {value:g}</translation>
        </message>
        <message>
            <source>λ = {value:g} is not a shielding coefficient (they lie near 0.7–1.0)</source>
            <translation>λ = {value:g} nie jest współczynnikiem ekranowania (leży w pobliżu 0,7–1,0)</translation>
        </message>
        <message>
            <source>{value:g} is not a deflector reading (at most {limit:g}); write it like {example}</source>
            <translation>{value:g} nie jest odczytem deflektora (najwyżej {limit:g}); wpisz np. {example}</translation>
        </message>
        <message>
            <source>needs "coefficients" (or an old card's "harmonics" or "table")</source>
            <translation>wymaga "coefficients" (lub "harmonics" albo "table" starej tabeli dewiacji)</translation>
        </message>
        <message>
            <source>{given:+.3f}° contradicts the coefficients, whose harmonic {name} is {computed:+.3f}°; give one of them, or export the card again</source>
            <translation>{given:+.3f}° jest sprzeczne ze współczynnikami, których harmoniczna {name} wynosi {computed:+.3f}°; podaj jedno z nich lub wyeksportuj tabelę ponownie</translation>
        </message>
        <message>
            <source>{deviation:+.2f}° on {heading:05.1f}° contradicts the coefficients, which give {computed:+.2f}° there; give one of them</source>
            <translation>{deviation:+.2f}° na {heading:05.1f}° jest sprzeczne ze współczynnikami, które dają tam {computed:+.2f}°; podaj jedno z nich</translation>
        </message>
        <message>
            <source>has no observations</source>
            <translation>brak obserwacji</translation>
        </message>
        <message>
            <source>needs at least one reading of the deflector ashore, like [44.5, 44.3]</source>
            <translation>wymaga co najmniej jednego odczytu deflektora na lądzie, np. [44.5, 44.3]</translation>
        </message>
        <message>
            <source>an error must be ≥ 0, got {value:g}</source>
            <translation>błąd musi być ≥ 0; otrzymano {value:g}</translation>
        </message>
        <message>
            <source>{value:g}° is not the error of a deviation reading (at most {limit:g}°); write it like 0.5</source>
            <translation>{value:g}° nie jest błędem odczytu dewiacji (najwyżej {limit:g}°); wpisz np. 0,5</translation>
        </message>
        <message>
            <source>{value:g} is not a relative error (write 1 % as 0.01)</source>
            <translation>{value:g} nie jest błędem względnym (1 % zapisz jako 0,01)</translation>
        </message>
        <message>
            <source>a number of {digits} digits is far too large; check the value</source>
            <translation>liczba o {digits} cyfrach jest zdecydowanie za duża; sprawdź wartość</translation>
        </message>
        <message>
            <source>duplicate key {key!r} in the document; give each key once</source>
            <translation>klucz {key!r} powtarza się w dokumencie; podaj każdy klucz raz</translation>
        </message>
        <message>
            <source>duplicate key {key!r} in {path}; give each key once</source>
            <translation>klucz {key!r} powtarza się w {path}; podaj każdy klucz raz</translation>
        </message>
        <message>
            <source>the number is too large to be represented; check the value</source>
            <translation>liczba jest za duża, by ją zapisać; sprawdź wartość</translation>
        </message>
        <message>
            <source>{constant} is not a number; write a finite number</source>
            <translation>{constant} nie jest liczbą; wpisz liczbę skończoną</translation>
        </message>
        <message>
            <source>the file is not text (UTF-8 JSON expected)</source>
            <translation>plik nie jest tekstowy (oczekiwano JSON w UTF-8)</translation>
        </message>
        <message>
            <source>not valid JSON: {reason} at line {line}, column {column}</source>
            <translation>niepoprawny JSON: {reason} w wierszu {line}, kolumnie {column}</translation>
        </message>
        <message>
            <source>the JSON is nested too deeply</source>
            <translation>JSON jest zagnieżdżony zbyt głęboko</translation>
        </message>
        <message>
            <source>not valid JSON: {reason}</source>
            <translation>niepoprawny JSON: {reason}</translation>
        </message>
        <message>
            <source>expected an object {{…}}, got {kind}</source>
            <translation>oczekiwano obiektu {{…}}; otrzymano {kind}</translation>
        </message>
        <message>
            <source>is missing</source>
            <translation>brak</translation>
        </message>
        <message>
            <source>expected a list […], got {kind}</source>
            <translation>oczekiwano listy […]; otrzymano {kind}</translation>
        </message>
        <message>
            <source>expected a number like {example}, got {kind}</source>
            <translation>oczekiwano liczby, np. {example}; otrzymano {kind}</translation>
        </message>
        <message>
            <source>expected a finite number like {example}, got {kind}</source>
            <translation>oczekiwano liczby skończonej, np. {example}; otrzymano {kind}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for {what}; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} ({what}); wpisz np. {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g}; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g}; wpisz np. {example}</translation>
        </message>
        <message>
            <source>expected a whole number from {low} to {high} like {example}, got {value:g}</source>
            <translation>oczekiwano liczby całkowitej od {low} do {high}, np. {example}; otrzymano {value:g}</translation>
        </message>
        <message>
            <source>must be positive, got {value:g}</source>
            <translation>musi być dodatni, otrzymano {value:g}</translation>
        </message>
        <message>
            <source>expected an angle in degrees, got {kind}</source>
            <translation>oczekiwano kąta w stopniach; otrzymano {kind}</translation>
        </message>
        <message>
            <source>nothing (null)</source>
            <translation>nic (null)</translation>
        </message>
        <message>
            <source>{value} (a truth value)</source>
            <translation>{value} (wartość logiczna)</translation>
        </message>
        <message>
            <source>an object {…}</source>
            <translation>obiekt {…}</translation>
        </message>
        <message>
            <source>a list […]</source>
            <translation>lista […]</translation>
        </message>
        <message>
            <source>the text {text}</source>
            <translation>tekst {text}</translation>
        </message>
        <message>
            <source>expected a number of degrees, got {value!r}</source>
            <translation>oczekiwano liczby stopni; otrzymano {value!r}</translation>
        </message>
        <message>
            <source>must be between {low:g}° and {high:g}°, got {value:g}</source>
            <translation>musi wynosić od {low:g}° do {high:g}°; otrzymano {value:g}</translation>
        </message>
        <message>
            <source>coefficients so large that no compass could settle: the compass heading would not increase steadily with the magnetic heading (A={A:.3g}°, B={B:.3g}°, C={C:.3g}°, D={D:.3g}°, E={E:.3g}°)</source>
            <translation>współczynniki tak duże, że żaden kompas by się nie ustalił: kurs kompasowy nie rósłby monotonicznie z kursem magnetycznym (A={A:.3g}°, B={B:.3g}°, C={C:.3g}°, D={D:.3g}°, E={E:.3g}°)</translation>
        </message>
        <message>
            <source>no settled compass has these approximate coefficients</source>
            <translation>żaden ustalony kompas nie ma takich współczynników przybliżonych</translation>
        </message>
        <message>
            <source>no compass that could settle has these approximate coefficients (A={A:g}°, B={B:g}°, C={C:g}°, D={D:g}°, E={E:g}°)</source>
            <translation>żaden kompas, który mógłby się ustalić, nie ma takich współczynników przybliżonych (A={A:g}°, B={B:g}°, C={C:g}°, D={D:g}°, E={E:g}°)</translation>
        </message>
        <message>
            <source>the heading is invalid (mode {mode})</source>
            <translation>kurs jest nieważny (tryb {mode})</translation>
        </message>
        <message>
            <source>the heading is typed in by hand, not measured (mode {mode})</source>
            <translation>kurs wpisany ręcznie, nie zmierzony (tryb {mode})</translation>
        </message>
        <message>
            <source>the heading is unknown (mode empty)</source>
            <translation>kurs nieznany (tryb pusty)</translation>
        </message>
        <message>
            <source>the heading is unknown (mode {mode})</source>
            <translation>kurs nieznany (tryb {mode})</translation>
        </message>
        <message>
            <source>no latitude (its field is empty or not ddmm.mm)</source>
            <translation>brak szerokości (pole puste lub nie w postaci ddmm.mm)</translation>
        </message>
        <message>
            <source>latitude {raw!r}: the minutes are not below 60</source>
            <translation>szerokość {raw!r}: minuty nie są mniejsze od 60</translation>
        </message>
        <message>
            <source>latitude without N or S</source>
            <translation>szerokość bez N lub S</translation>
        </message>
        <message>
            <source>no longitude (its field is empty or not ddmm.mm)</source>
            <translation>brak długości (pole puste lub nie w postaci ddmm.mm)</translation>
        </message>
        <message>
            <source>longitude {raw!r}: the minutes are not below 60</source>
            <translation>długość {raw!r}: minuty nie są mniejsze od 60</translation>
        </message>
        <message>
            <source>longitude without E or W</source>
            <translation>długość bez E lub W</translation>
        </message>
        <message>
            <source>{value!r} is not a number</source>
            <translation>{value!r} nie jest liczbą</translation>
        </message>
        <message>
            <source>{sentence} is not a magnetic compass's own heading (HDG): only that is corrected through the card</source>
            <translation>{sentence} nie jest własnym kursem kompasu magnetycznego (HDG): tylko on jest poprawiany przez tabelę dewiacji</translation>
        </message>
        <message>
            <source>no variation: the compass sends none and none is known for the ship's position</source>
            <translation>brak deklinacji: kompas jej nie przesyła, a dla pozycji statku nie jest znana</translation>
        </message>
        <message>
            <source>not text (bytes that are not ASCII): wrong baud rate?</source>
            <translation>to nie tekst (bajty spoza ASCII): zła prędkość transmisji?</translation>
        </message>
        <message>
            <source>not ASCII text: wrong baud rate?</source>
            <translation>tekst spoza ASCII: zła prędkość transmisji?</translation>
        </message>
        <message>
            <source>a tag block (\…\) without its end</source>
            <translation>blok znaczników (\…\) bez końca</translation>
        </message>
        <message>
            <source>not an NMEA sentence (no $ at the start): {text}</source>
            <translation>to nie zdanie NMEA (brak $ na początku): {text}</translation>
        </message>
        <message>
            <source>{length} characters: far too long for a sentence</source>
            <translation>znaków: {length} — o wiele za długie jak na zdanie</translation>
        </message>
        <message>
            <source>no checksum (*hh at the end): the sentence may be cut</source>
            <translation>brak sumy kontrolnej (*hh na końcu): zdanie mogło zostać ucięte</translation>
        </message>
        <message>
            <source>bad checksum *{sent} (should be *{right}): the data are damaged</source>
            <translation>zła suma kontrolna *{sent} (powinna być *{right}): dane są uszkodzone</translation>
        </message>
        <message>
            <source>malformed: {error}</source>
            <translation>błędny format: {error}</translation>
        </message>
        <message>
            <source>malformed sentence</source>
            <translation>zdanie w błędnym formacie</translation>
        </message>
        <message>
            <source>no heading (its field is empty): the instrument has none to give</source>
            <translation>brak kursu (pole puste): przyrząd nie ma czego podać</translation>
        </message>
        <message>
            <source>heading {value:g} is not between 0 and 360</source>
            <translation>kurs {value:g} nie mieści się między 0 a 360</translation>
        </message>
        <message>
            <source>unit {unit!r}: an HDT heading is true (T)</source>
            <translation>jednostka {unit!r}: kurs HDT jest rzeczywisty (T)</translation>
        </message>
        <message>
            <source>unit {unit!r}: an HDM heading is magnetic (M)</source>
            <translation>jednostka {unit!r}: kurs HDM jest magnetyczny (M)</translation>
        </message>
        <message>
            <source>no valid position (status empty, not A)</source>
            <translation>brak ważnej pozycji (status pusty, nie A)</translation>
        </message>
        <message>
            <source>no valid position (status {status}, not A)</source>
            <translation>brak ważnej pozycji (status {status}, nie A)</translation>
        </message>
        <message>
            <source>no valid position (the receiver says: no fix)</source>
            <translation>brak ważnej pozycji (odbiornik podaje: brak pozycji)</translation>
        </message>
        <message>
            <source>no valid position (fix quality empty)</source>
            <translation>brak ważnej pozycji (jakość pozycji pusta)</translation>
        </message>
        <message>
            <source>no valid position (fix quality {quality})</source>
            <translation>brak ważnej pozycji (jakość pozycji {quality})</translation>
        </message>
        <message>
            <source>no date and time (a field is empty)</source>
            <translation>brak daty i czasu (pole puste)</translation>
        </message>
        <message>
            <source>not a real date: {error}</source>
            <translation>nieistniejąca data: {error}</translation>
        </message>
        <message>
            <source>the year {year} cannot be today's</source>
            <translation>rok {year} nie może być bieżącym</translation>
        </message>
        <message>
            <source>53°25.8'N 014°33.0'E, 53 25.8 N 14 33.0 E or 53.43 14.55</source>
            <translation>53°25,8'N 014°33,0'E; 53 25,8 N 14 33,0 E lub 53,43 14,55</translation>
        </message>
        <message>
            <source>2026-12-14 02:05Z, 2026-12-14T02:05:30Z or 2026-12-14 03:05+01:00</source>
            <translation>2026-12-14 02:05Z; 2026-12-14T02:05:30Z lub 2026-12-14 03:05+01:00</translation>
        </message>
        <message>
            <source>53°25.8'N, 53 25.8 N or 53.43</source>
            <translation>53°25,8'N; 53 25,8 N lub 53,43</translation>
        </message>
        <message>
            <source>014°33.0'E, 14 33.0 E or 14.55</source>
            <translation>014°33,0'E; 14 33,0 E lub 14,55</translation>
        </message>
        <message>
            <source>expected a text like {example}, got {value!r}</source>
            <translation>oczekiwano tekstu, np. {example}; otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{value} is not between 90°S and 90°N</source>
            <translation>{value} nie leży między 90°S a 90°N</translation>
        </message>
        <message>
            <source>{value} is not between 180°W and 180°E</source>
            <translation>{value} nie leży między 180°W a 180°E</translation>
        </message>
        <message>
            <source>{text!r}: a latitude is N or S; write it like {example}</source>
            <translation>{text!r}: szerokość jest N lub S; wpisz np. {example}</translation>
        </message>
        <message>
            <source>{text!r}: a longitude is E or W; write it like {example}</source>
            <translation>{text!r}: długość jest E lub W; wpisz np. {example}</translation>
        </message>
        <message>
            <source>{text!r} has both a sign and {letter}; give one, like {example}</source>
            <translation>{text!r} ma zarówno znak, jak i {letter}; podaj jedno, np. {example}</translation>
        </message>
        <message>
            <source>{text!r} is beyond {limit:g}°; write it like {example}</source>
            <translation>{text!r} przekracza {limit:g}°; wpisz np. {example}</translation>
        </message>
        <message>
            <source>expected a number or a text like {example}, got {value!r}</source>
            <translation>oczekiwano liczby lub tekstu, np. {example}; otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{text!r}: give the latitude first, then the longitude</source>
            <translation>{text!r}: podaj najpierw szerokość, potem długość</translation>
        </message>
        <message>
            <source>{text!r} has no zone; add Z for UTC or the zone, like {example}</source>
            <translation>{text!r} nie ma strefy czasowej; dodaj Z dla UTC lub strefę, np. {example}</translation>
        </message>
        <message>
            <source>{text!r} is not a real date and time; write it like {example}</source>
            <translation>{text!r} nie jest prawdziwą datą i godziną; wpisz np. {example}</translation>
        </message>
        <message>
            <source>{zone} is not a time zone; write it like {example}</source>
            <translation>{zone} nie jest strefą czasową; wpisz np. {example}</translation>
        </message>
        <message>
            <source>{text!r} is outside 1900–2100</source>
            <translation>{text!r} jest poza zakresem 1900–2100</translation>
        </message>
        <message>
            <source>expected the card format's version number, like {version}, got {kind}</source>
            <translation>oczekiwano numeru wersji formatu tabeli dewiacji, np. {version}; otrzymano {kind}</translation>
        </message>
        <message>
            <source>{value} is not a version of the card format (this program reads {version})</source>
            <translation>{value} nie jest wersją formatu tabeli dewiacji (program czyta wersję {version})</translation>
        </message>
        <message>
            <source>expected the survey format's version number, like {version}, got {kind}</source>
            <translation>oczekiwano numeru wersji formatu prac dewiacyjnych, np. {version}; otrzymano {kind}</translation>
        </message>
        <message>
            <source>{value} is not a version of the survey format (this program reads {version})</source>
            <translation>{value} nie jest wersją formatu prac dewiacyjnych (program czyta wersję {version})</translation>
        </message>
        <message>
            <source>is longer than {limit} characters</source>
            <translation>jest dłuższe niż {limit} znaków</translation>
        </message>
        <message>
            <source>is not a single-heading update record: {reason}</source>
            <translation>nie jest zapisem aktualizacji na jednym kursie: {reason}</translation>
        </message>
        <message>
            <source>is not a record of corrector positions: {reason}</source>
            <translation>nie jest zapisem położenia korektorów: {reason}</translation>
        </message>
        <message>
            <source>is not a deviation card: {reason}</source>
            <translation>nie jest tabelą dewiacji: {reason}</translation>
        </message>
        <message>
            <source>version {value} was written by a newer compass_gui; update the program (this one reads version {version})</source>
            <translation>wersję {value} zapisał nowszy compass_gui; zaktualizuj program (ten czyta wersję {version})</translation>
        </message>
        <message>
            <source>the year {year} is outside {first}–{last}; check the date</source>
            <translation>rok {year} jest poza zakresem {first}–{last}; sprawdź datę</translation>
        </message>
        <message>
            <source>expected a date like 2026-03-14, got {kind}</source>
            <translation>oczekiwano daty w postaci 2026-03-14; otrzymano {kind}</translation>
        </message>
        <message>
            <source>{text} is not a date like 2026-03-14</source>
            <translation>{text} nie jest datą w postaci 2026-03-14</translation>
        </message>
        <message>
            <source>expected a date and time like 2026-03-14T09:30:00, got {kind}</source>
            <translation>oczekiwano daty i godziny w postaci 2026-03-14T09:30:00; otrzymano {kind}</translation>
        </message>
        <message>
            <source>{text} is not a date and time like 2026-03-14T09:30:00</source>
            <translation>{text} nie jest datą i godziną w postaci 2026-03-14T09:30:00</translation>
        </message>
        <message>
            <source>expected text, got {kind}</source>
            <translation>oczekiwano tekstu; otrzymano {kind}</translation>
        </message>
        <message>
            <source>a vessel needs a name</source>
            <translation>statek musi mieć nazwę</translation>
        </message>
        <message>
            <source>expected an object {…}</source>
            <translation>oczekiwano obiektu {…}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for an angle in degrees; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} dla kąta w stopniach; wpisz np. {example}</translation>
        </message>
        <message>
            <source>expected true or false, got {kind}</source>
            <translation>oczekiwano true lub false; otrzymano {kind}</translation>
        </message>
        <message>
            <source>expected true, false or null, got {kind}</source>
            <translation>oczekiwano true, false lub null; otrzymano {kind}</translation>
        </message>
        <message>
            <source>{name} must be a finite number, got {value!r}</source>
            <translation>{name} musi być liczbą skończoną; otrzymano {value!r}</translation>
        </message>
        <message>
            <source>{value:g}° is not a deviation coefficient; write degrees, like 2.5</source>
            <translation>{value:g}° nie jest współczynnikiem dewiacji; wpisz stopnie, np. 2,5</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the horizontal intensity H in µT; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} dla składowej poziomej H w µT; wpisz np. {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the vertical intensity Z in µT; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} dla składowej pionowej Z w µT; wpisz np. {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the dip in degrees; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} dla inklinacji w stopniach; wpisz np. {example}</translation>
        </message>
        <message>
            <source>is not a condition of a card (they are {keys})</source>
            <translation>nie jest warunkiem tabeli dewiacji (dozwolone: {keys})</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the residual tolerance in degrees; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} dla tolerancji dewiacji resztkowej w stopniach; wpisz np. {example}</translation>
        </message>
        <message>
            <source>this is a {text} file, not a deviation card</source>
            <translation>to plik {text}, a nie tabela dewiacji</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for a latitude in degrees, north +; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} dla szerokości w stopniach (północna +); wpisz np. {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for a longitude in degrees, east +; write it like {example}</source>
            <translation>{value:g} jest poza zakresem {low:g}–{high:g} dla długości w stopniach (wschodnia +); wpisz np. {example}</translation>
        </message>
        <message>
            <source>expected {{"lat": 53.43, "lon": 14.55}} or a text like {example}, got {kind}</source>
            <translation>oczekiwano {{"lat": 53.43, "lon": 14.55}} lub tekstu, np. {example}; otrzymano {kind}</translation>
        </message>
        <message>
            <source>is not part of a position (lat, lon)</source>
            <translation>nie jest częścią pozycji (lat, lon)</translation>
        </message>
        <message>
            <source>expected a time like {example}, got {kind}</source>
            <translation>oczekiwano czasu, np. {example}; otrzymano {kind}</translation>
        </message>
        <message>
            <source>this is not a compass_gui survey file ({text})</source>
            <translation>to nie jest plik prac dewiacyjnych compass_gui ({text})</translation>
        </message>
        <message>
            <source>must be full, lambda or update</source>
            <translation>musi być full, lambda lub update</translation>
        </message>
        <message>
            <source>must be open, finished or abandoned</source>
            <translation>musi być open, finished lub abandoned</translation>
        </message>
        <message>
            <source>give both times with a time zone, or both without</source>
            <translation>podaj oba czasy ze strefą czasową albo oba bez niej</translation>
        </message>
        <message>
            <source>{finished} is before the survey started ({started}); check the times</source>
            <translation>{finished} jest przed rozpoczęciem prac ({started}); sprawdź czasy</translation>
        </message>
        <message>
            <source>must be one of {choices}</source>
            <translation>musi być jednym z: {choices}</translation>
        </message>
        <message>
            <source>{text!r} is not seven digits, like 9074729</source>
            <translation>{text!r} to nie siedem cyfr (np. 9074729)</translation>
        </message>
        <message>
            <source>{number} fails its check digit; check the number</source>
            <translation>{number} ma błędną cyfrę kontrolną; sprawdź numer</translation>
        </message>
        <message>
            <source>{value} is not between {low:g} and {high:g}</source>
            <translation>{value} nie leży między {low:g} a {high:g}</translation>
        </message>
        <message>
            <source>λ = {value:g} is not a shielding coefficient</source>
            <translation>λ = {value:g} nie jest współczynnikiem ekranowania</translation>
        </message>
        <message>
            <source>{value} is not a residual tolerance (between {low:g}° and {high:g}°)</source>
            <translation>{value} nie jest tolerancją dewiacji resztkowej (od {low:g}° do {high:g}°)</translation>
        </message>
        <message>
            <source>the time of an observation must carry its zone (UTC)</source>
            <translation>czas obserwacji musi mieć strefę czasową (UTC)</translation>
        </message>
        <message>
            <source>the time of a check must carry its zone (UTC)</source>
            <translation>czas kontroli musi mieć strefę czasową (UTC)</translation>
        </message>
        <message>
            <source>{value} is not a number</source>
            <translation>{value} to nie liczba</translation>
        </message>
        <message>
            <source>{value:g}° is outside 0–360°</source>
            <translation>{value:g}° jest poza zakresem 0–360°</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±90°</source>
            <translation>{value:g}° przekracza ±90°</translation>
        </message>
        <message>
            <source>these readings give a deviation of {deviation:+.1f}°, which no compass has; check the bearings and the sign of the variation</source>
            <translation>te odczyty dają dewiację {deviation:+.1f}°, jakiej nie ma żaden kompas; sprawdź namiary i znak deklinacji</translation>
        </message>
        <message>
            <source>needs at least one reading of the deflector ashore</source>
            <translation>potrzebny jest co najmniej jeden odczyt deflektora na lądzie</translation>
        </message>
        <message>
            <source>every reading must be a finite number</source>
            <translation>każdy odczyt musi być liczbą skończoną</translation>
        </message>
        <message>
            <source>a deflector reading must be positive</source>
            <translation>odczyt deflektora musi być dodatni</translation>
        </message>
        <message>
            <source>{value:g} is no deflector reading</source>
            <translation>{value:g} nie jest odczytem deflektora</translation>
        </message>
        <message>
            <source>no deflector readings aboard were given</source>
            <translation>nie podano odczytów deflektora na statku</translation>
        </message>
        <message>
            <source>the readings aboard must lie between {low:g} and {high:g} times the shore reading ({shore:g}); check that both are of the same deflector</source>
            <translation>odczyty na statku muszą wynosić od {low:g} do {high:g} odczytu na lądzie ({shore:g}); sprawdź, czy oba pochodzą z tego samego deflektora</translation>
        </message>
        <message>
            <source>the deviation on {heading} is missing; give the deviation on every heading, or the card's coefficients</source>
            <translation>brak dewiacji na KK {heading}; podaj dewiację na każdym kursie lub współczynniki tabeli</translation>
        </message>
        <message>
            <source>this ship's compass cannot settle on every heading (its heading does not increase steadily with the ship's)</source>
            <translation>kompas tego statku nie może się ustalić na każdym kursie (jego kurs nie rośnie monotonicznie z kursem statku)</translation>
        </message>
        <message>
            <source>λ = {value:g} is not a shielding coefficient (it lies below 2)</source>
            <translation>λ = {value:g} nie jest współczynnikiem ekranowania (jest on mniejszy od 2)</translation>
        </message>
        <message>
            <source>these readings give B = {B:+.1f}°, C = {C:+.1f}°, more than any settled compass could have; check the deviation's sign, the deflector readings and λ</source>
            <translation>te odczyty dają B = {B:+.1f}°, C = {C:+.1f}°, więcej niż może mieć ustalony kompas; sprawdź znak dewiacji, odczyty deflektora i λ</translation>
        </message>
        <message>
            <source>must be a finite number, got {value!r}</source>
            <translation>musi być liczbą skończoną, otrzymano {value!r}</translation>
        </message>
        <message>
            <source>a deflector reading must be positive, got {value:g}</source>
            <translation>odczyt deflektora musi być dodatni, otrzymano {value:g}</translation>
        </message>
        <message>
            <source>these headings cannot separate the five coefficients; observe on more different headings, spread round the compass</source>
            <translation>te kursy nie rozdzielają pięciu współczynników; obserwuj na większej liczbie różnych kursów, rozłożonych wokół całej róży</translation>
        </message>
        <message>
            <source>a-priori errors must be positive</source>
            <translation>błędy a priori muszą być dodatnie</translation>
        </message>
        <message>
            <source>fewer headings than unknowns: the five coefficients need deviations on at least five different compass headings, got {count}</source>
            <translation>mniej kursów niż niewiadomych: pięć współczynników wymaga dewiacji na co najmniej pięciu różnych kursach kompasowych, otrzymano {count}</translation>
        </message>
        <message>
            <source>must be a positive reading, got {value:g}</source>
            <translation>musi być dodatnim odczytem, otrzymano {value:g}</translation>
        </message>
        <message>
            <source>the fit did not converge</source>
            <translation>dopasowanie nie zbiegło się</translation>
        </message>
        <message>
            <source>these observations fit no compass that could settle on every heading; check the signs (easterly positive) and the headings</source>
            <translation>te obserwacje nie pasują do żadnego kompasu, który mógłby się ustalić na każdym kursie; sprawdź znaki (wschodnia dodatnia) i kursy</translation>
        </message>
        <message>
            <source>these readings give λ = {value:.4g}, which no compass has (λ lies between 0 and 2, usually 0.6–1.1): check the shore reading and the deflector readings aboard</source>
            <translation>te odczyty dają λ = {value:.4g}, jakiego nie ma żaden kompas (λ leży między 0 a 2, zwykle 0,6–1,1): sprawdź odczyt na lądzie i odczyty deflektora na statku</translation>
        </message>
        <message>
            <source>cannot be read ({reason})</source>
            <translation>nie można odczytać ({reason})</translation>
        </message>
        <message>
            <source>the backup {final} does not check out ({problem}); the older backups were kept</source>
            <translation>kopia zapasowa {final} nie przeszła kontroli ({problem}); starsze kopie zachowano</translation>
        </message>
        <message>
            <source>the copy does not check out ({problem})</source>
            <translation>kopia nie przeszła kontroli ({problem})</translation>
        </message>
        <message>
            <source>could not write a backup in {folder}: {reason}; the compass log itself is unchanged</source>
            <translation>nie udało się zapisać kopii zapasowej w {folder}: {reason}; sam dziennik kompasu bez zmian</translation>
        </message>
        <message>
            <source>the backup {path} cannot be restored: {why}; the compass log was not changed</source>
            <translation>nie można przywrócić kopii zapasowej {path}: {why}; dziennik kompasu nie został zmieniony</translation>
        </message>
        <message>
            <source>the file is not there any more</source>
            <translation>pliku już nie ma</translation>
        </message>
        <message>
            <source>it is damaged ({problem})</source>
            <translation>jest uszkodzona ({problem})</translation>
        </message>
        <message>
            <source>it is not a compass log</source>
            <translation>to nie jest dziennik kompasu</translation>
        </message>
        <message>
            <source>it was written by a newer compass-gui</source>
            <translation>została zapisana nowszą wersją compass-gui</translation>
        </message>
        <message>
            <source>the disk is full</source>
            <translation>dysk jest pełny</translation>
        </message>
        <message>
            <source>the disk is read-only</source>
            <translation>dysk jest tylko do odczytu</translation>
        </message>
        <message>
            <source>access was refused</source>
            <translation>odmówiono dostępu</translation>
        </message>
        <message>
            <source>could not write the backup {path}: {reason}; the compass log itself is unchanged</source>
            <translation>nie udało się zapisać kopii zapasowej {path}: {reason}; sam dziennik kompasu bez zmian</translation>
        </message>
        <message>
            <source>the compass log {path} is read-only ({why}); make it writable or start with --data-dir on another folder</source>
            <translation>dziennik kompasu {path} jest tylko do odczytu ({why}); zezwól na zapis lub uruchom z --data-dir w innym folderze</translation>
        </message>
        <message>
            <source>the compass log is read-only</source>
            <translation>dziennik kompasu jest tylko do odczytu</translation>
        </message>
        <message>
            <source>another program is using the compass log</source>
            <translation>dziennik kompasu jest używany przez inny program</translation>
        </message>
        <message>
            <source>close it and try again</source>
            <translation>zamknij go i spróbuj ponownie</translation>
        </message>
        <message>
            <source>the operating system refused access</source>
            <translation>system operacyjny odmówił dostępu</translation>
        </message>
        <message>
            <source>check the file's permissions</source>
            <translation>sprawdź uprawnienia pliku</translation>
        </message>
        <message>
            <source>free some space and try again</source>
            <translation>zwolnij miejsce i spróbuj ponownie</translation>
        </message>
        <message>
            <source>make it writable, or start with --data-dir on another folder</source>
            <translation>zezwól na zapis lub uruchom z --data-dir w innym folderze</translation>
        </message>
        <message>
            <source>the disk could not be written</source>
            <translation>nie udało się zapisać na dysku</translation>
        </message>
        <message>
            <source>check that the disk is still there and works, then try again</source>
            <translation>sprawdź, czy dysk jest podłączony i działa, i spróbuj ponownie</translation>
        </message>
        <message>
            <source>the compass log is damaged</source>
            <translation>dziennik kompasu jest uszkodzony</translation>
        </message>
        <message>
            <source>restart compass-gui: it sets the damaged log aside and offers the latest backup</source>
            <translation>uruchom ponownie compass-gui: odłoży uszkodzony dziennik i zaproponuje najnowszą kopię zapasową</translation>
        </message>
        <message>
            <source>the file is not a compass log (not an SQLite database)</source>
            <translation>plik nie jest dziennikiem kompasu (nie jest bazą danych SQLite)</translation>
        </message>
        <message>
            <source>restart compass-gui: it sets the file aside and offers the latest backup</source>
            <translation>uruchom ponownie compass-gui: odłoży plik i zaproponuje najnowszą kopię zapasową</translation>
        </message>
        <message>
            <source>the file could not be opened</source>
            <translation>nie udało się otworzyć pliku</translation>
        </message>
        <message>
            <source>check that its folder exists and can be written</source>
            <translation>sprawdź, czy jego folder istnieje i pozwala na zapis</translation>
        </message>
        <message>
            <source>the computer ran out of memory</source>
            <translation>zabrakło pamięci komputera</translation>
        </message>
        <message>
            <source>close other programs and try again</source>
            <translation>zamknij inne programy i spróbuj ponownie</translation>
        </message>
        <message>
            <source>the record is too large</source>
            <translation>zapis jest za duży</translation>
        </message>
        <message>
            <source>shorten it</source>
            <translation>skróć go</translation>
        </message>
        <message>
            <source>the file is too large for this system</source>
            <translation>plik jest za duży dla tego systemu</translation>
        </message>
        <message>
            <source>the compass log is closed</source>
            <translation>dziennik kompasu jest zamknięty</translation>
        </message>
        <message>
            <source>the disk could not be read</source>
            <translation>nie udało się odczytać dysku</translation>
        </message>
        <message>
            <source>could not save to the compass log {path}</source>
            <translation>nie udało się zapisać w dzienniku kompasu {path}</translation>
        </message>
        <message>
            <source>could not save to the compass log</source>
            <translation>nie udało się zapisać w dzienniku kompasu</translation>
        </message>
        <message>
            <source>could not read the compass log {path}</source>
            <translation>nie udało się odczytać dziennika kompasu {path}</translation>
        </message>
        <message>
            <source>could not read the compass log</source>
            <translation>nie udało się odczytać dziennika kompasu</translation>
        </message>
        <message>
            <source>{what}: {reason}; nothing of this change was saved — {advice}</source>
            <translation>{what}: {reason}; nic z tej zmiany nie zapisano — {advice}</translation>
        </message>
        <message>
            <source>{what}: {reason}; nothing of this change was saved</source>
            <translation>{what}: {reason}; nic z tej zmiany nie zapisano</translation>
        </message>
        <message>
            <source>{what}: {reason} — {advice}</source>
            <translation>{what}: {reason} — {advice}</translation>
        </message>
        <message>
            <source>the change breaks a rule of the log ({error})</source>
            <translation>zmiana narusza regułę dziennika ({error})</translation>
        </message>
        <message>
            <source>the compass log in {folder} is open in another compass-gui; close that one first (two programs writing one log could lose readings)</source>
            <translation>dziennik kompasu w {folder} jest otwarty w innym compass-gui; najpierw go zamknij (dwa programy zapisujące jeden dziennik mogą zgubić odczyty)</translation>
        </message>
        <message>
            <source>{what} has {records}; deleting it would delete them too</source>
            <translation>{what}: {records}; usunięcie usunie także je</translation>
        </message>
        <message>
            <source>vessel {id}</source>
            <translation>statek {id}</translation>
        </message>
        <message>
            <source>compass {id}</source>
            <translation>kompas {id}</translation>
        </message>
        <message>
            <source>card {id}</source>
            <translation>tabela {id}</translation>
        </message>
        <message>
            <source>survey {id}</source>
            <translation>prace dewiacyjne {id}</translation>
        </message>
        <message>
            <source>check {id}</source>
            <translation>kontrola {id}</translation>
        </message>
        <message>
            <source>observation {id}</source>
            <translation>obserwacja {id}</translation>
        </message>
        <message>
            <source>the vessel has not been stored yet</source>
            <translation>statek nie został jeszcze zapisany</translation>
        </message>
        <message>
            <source>the compass has not been stored yet</source>
            <translation>kompas nie został jeszcze zapisany</translation>
        </message>
        <message>
            <source>the card has not been stored yet</source>
            <translation>tabela nie została jeszcze zapisana</translation>
        </message>
        <message>
            <source>the survey has not been stored yet</source>
            <translation>prace dewiacyjne nie zostały jeszcze zapisane</translation>
        </message>
        <message>
            <source>the check has not been stored yet</source>
            <translation>kontrola nie została jeszcze zapisana</translation>
        </message>
        <message>
            <source>{what} is not in the compass log</source>
            <translation>{what} — brak w dzienniku kompasu</translation>
        </message>
        <message>
            <source>expected a number of degrees, got {value}</source>
            <translation>oczekiwano liczby stopni, podano {value}</translation>
        </message>
        <message>
            <source>a deflector reading is a positive number, not {value}</source>
            <translation>odczyt deflektora to liczba dodatnia, a nie {value}</translation>
        </message>
        <message>
            <source>expected JSON text, got {value}</source>
            <translation>oczekiwano tekstu JSON, podano {value}</translation>
        </message>
        <message>
            <source>is missing, though {other} is given</source>
            <translation>brak, choć podano {other}</translation>
        </message>
        <message>
            <source>expected a time like {example}, got {value}</source>
            <translation>oczekiwano czasu w postaci {example}, podano {value}</translation>
        </message>
        <message>
            <source>expected 0 or 1, got {value}</source>
            <translation>oczekiwano 0 lub 1, podano {value}</translation>
        </message>
        <message>
            <source>expected text, got {value}</source>
            <translation>oczekiwano tekstu, podano {value}</translation>
        </message>
        <message>
            <source>expected a JSON object, got {value}</source>
            <translation>oczekiwano obiektu JSON, podano {value}</translation>
        </message>
        <message>
            <source>expected a list of readings, got {value}</source>
            <translation>oczekiwano listy odczytów, podano {value}</translation>
        </message>
        <message>
            <source>expected a number, got {value}</source>
            <translation>oczekiwano liczby, podano {value}</translation>
        </message>
        <message>
            <source>expected a compass's id, got {value}</source>
            <translation>oczekiwano identyfikatora kompasu, podano {value}</translation>
        </message>
        <message>
            <source>expected one of {sources}, got {value}</source>
            <translation>oczekiwano jednego z: {sources}, podano {value}</translation>
        </message>
        <message>
            <source>vessel {name}</source>
            <translation>statek {name}</translation>
        </message>
        <message>
            <source>is already in the compass log (check {id})</source>
            <translation>jest już w dzienniku kompasu (kontrola {id})</translation>
        </message>
        <message>
            <source>cannot be kept in the log ({error})</source>
            <translation>nie może być przechowywany w dzienniku ({error})</translation>
        </message>
        <message>
            <source>{value} are not readings</source>
            <translation>{value} to nie odczyty</translation>
        </message>
        <message>
            <source>cannot be read in the compass log ({error})</source>
            <translation>nie można odczytać w dzienniku kompasu ({error})</translation>
        </message>
        <message>
            <source>the compass log {path} is damaged ({reason})</source>
            <translation>dziennik kompasu {path} jest uszkodzony ({reason})</translation>
        </message>
        <message>
            <source>it is on a read-only disk or file system</source>
            <translation>jest na dysku lub w systemie plików tylko do odczytu</translation>
        </message>
        <message>
            <source>its folder {folder} does not let this user create files, and the log needs its -wal and -shm journal files beside it</source>
            <translation>jego folder {folder} nie pozwala temu użytkownikowi tworzyć plików, a dziennik potrzebuje obok plików -wal i -shm</translation>
        </message>
        <message>
            <source>the file does not let this user write to it</source>
            <translation>plik nie pozwala temu użytkownikowi na zapis</translation>
        </message>
        <message>
            <source>it cannot be written</source>
            <translation>nie można do niego zapisywać</translation>
        </message>
        <message>
            <source>its folder {folder} cannot be created ({why})</source>
            <translation>nie można utworzyć jego folderu {folder} ({why})</translation>
        </message>
        <message>
            <source>the file {path} is an SQLite database but not a compass log (it has the tables {tables}); move it out of {folder} or start with --data-dir on another folder</source>
            <translation>plik {path} jest bazą danych SQLite, ale nie dziennikiem kompasu (ma tabele {tables}); przenieś go z {folder} lub uruchom z --data-dir w innym folderze</translation>
        </message>
        <message>
            <source>the file is another program's database</source>
            <translation>plik jest bazą danych innego programu</translation>
        </message>
        <message>
            <source>the compass log {path} is damaged ({reason}) and could not be set aside ({why}); move it and its -wal and -shm out of {folder}, then start again</source>
            <translation>dziennik kompasu {path} jest uszkodzony ({reason}) i nie można go odłożyć ({why}); przenieś go wraz z -wal i -shm z {folder} i uruchom ponownie</translation>
        </message>
        <message>
            <source>its journal {name} cannot be read ({why})</source>
            <translation>jego dziennik transakcji {name} jest nieczytelny ({why})</translation>
        </message>
        <message>
            <source>its journal {name} is not an SQLite journal</source>
            <translation>jego dziennik transakcji {name} nie jest dziennikiem SQLite</translation>
        </message>
        <message>
            <source>its journal {name} is damaged</source>
            <translation>jego dziennik transakcji {name} jest uszkodzony</translation>
        </message>
        <message>
            <source>this compass log was written by a newer compass-gui (schema {version}, this program knows {known}); update the program to open it</source>
            <translation>ten dziennik kompasu zapisała nowsza wersja compass-gui (schemat {version}, ten program zna {known}); zaktualizuj program, aby go otworzyć</translation>
        </message>
        <message>
            <source>the deviation is missing</source>
            <translation>brak dewiacji</translation>
        </message>
        <message>
            <source>give at least one reading, like 41.2 (several: 41.2 41.5 41.3)</source>
            <translation>podaj co najmniej jeden odczyt, np. 41,2 (kilka: 41,2 41,5 41,3)</translation>
        </message>
        <message>
            <source>cannot read {text!r}; write readings like 41.2 41.5 41.3</source>
            <translation>nie można odczytać {text!r}; wpisz odczyty tak: 41,2 41,5 41,3</translation>
        </message>
        <message>
            <source>a deflector reading must be a positive number, got {text!r}</source>
            <translation>odczyt deflektora musi być liczbą dodatnią, podano {text!r}</translation>
        </message>
        <message>
            <source>{text} is no deflector reading (they lie far below 10⁷)</source>
            <translation>{text} to nie odczyt deflektora (są znacznie poniżej 10⁷)</translation>
        </message>
        <message>
            <source>is missing; choose the sun, Polaris or a star</source>
            <translation>brak; wybierz Słońce, Gwiazdę Polarną lub gwiazdę</translation>
        </message>
        <message>
            <source>{message}; or the time alone, like 14:05</source>
            <translation>{message}; albo sama godzina, np. 14:05</translation>
        </message>
        <message>
            <source>{text!r} is not a time of day; write it like {example}</source>
            <translation>{text!r} to nie pora dnia; wpisz tak: {example}</translation>
        </message>
        <message>
            <source>is missing; write it like {example}</source>
            <translation>brak; wpisz tak: {example}</translation>
        </message>
        <message>
            <source>unknown source {source!r}</source>
            <translation>nieznane źródło {source!r}</translation>
        </message>
        <message>
            <source>is needed to reduce this observation</source>
            <translation>jest potrzebny do opracowania tej obserwacji</translation>
        </message>
        <message>
            <source>is needed for a celestial bearing (the azimuth depends on it); write it like {example}</source>
            <translation>jest potrzebna do namiaru ciała niebieskiego (zależy od niej azymut); wpisz tak: {example}</translation>
        </message>
        <message>
            <source>cannot read {text!r}; write a number like {example}</source>
            <translation>nie można odczytać {text!r}; wpisz liczbę, np. {example}</translation>
        </message>
        <message>
            <source>{value:g} is not between {low:g} and {high:g}; write a number like {example}</source>
            <translation>{value:g} nie mieści się między {low:g} a {high:g}; wpisz liczbę, np. {example}</translation>
        </message>
        <message>
            <source>this survey cannot be resumed here</source>
            <translation>tych prac dewiacyjnych nie można tu wznowić</translation>
        </message>
        <message>
            <source>record the corrector's position for this step first</source>
            <translation>najpierw zapisz położenie korektora w tym kroku</translation>
        </message>
        <message>
            <source>observe the deviation on this step first</source>
            <translation>najpierw wyznacz dewiację w tym kroku</translation>
        </message>
        <message>
            <source>finish the step under way first</source>
            <translation>najpierw zakończ bieżący krok</translation>
        </message>
        <message>
            <source>no shore reading</source>
            <translation>brak odczytu na lądzie</translation>
        </message>
        <message>
            <source>{value:g} is not a plausible error</source>
            <translation>{value:g} to nieprawdopodobny błąd</translation>
        </message>
        <message>
            <source>no observation has been entered yet</source>
            <translation>nie wprowadzono jeszcze obserwacji</translation>
        </message>
        <message>
            <source>the observation is incomplete</source>
            <translation>obserwacja jest niepełna</translation>
        </message>
        <message>
            <source>is too large to be a card or a survey</source>
            <translation>jest za duży na tabelę lub prace dewiacyjne</translation>
        </message>
        <message>
            <source>cannot be read ({why})</source>
            <translation>nie można odczytać ({why})</translation>
        </message>
        <message>
            <source>expected a card or a survey (a JSON object)</source>
            <translation>oczekiwano tabeli lub prac dewiacyjnych (obiekt JSON)</translation>
        </message>
        <message>
            <source>must be one of {positions}</source>
            <translation>musi być jednym z: {positions}</translation>
        </message>
        <message>
            <source>there is no card in force to update</source>
            <translation>brak obowiązującej tabeli do aktualizacji</translation>
        </message>
        <message>
            <source>B and C cannot be estimated: {message}</source>
            <translation>nie można oszacować B i C: {message}</translation>
        </message>
        <message>
            <source>this card is already in the compass log; nothing was added</source>
            <translation>ta tabela jest już w dzienniku kompasu; nic nie dodano</translation>
        </message>
        <message>
            <source>this survey is already in the compass log; nothing was added</source>
            <translation>te prace dewiacyjne są już w dzienniku kompasu; nic nie dodano</translation>
        </message>
        <message>
            <source>a deflector reading aboard is compared with one ashore: give it (it is kept)</source>
            <translation>odczyt deflektora na statku porównuje się z odczytem na lądzie: podaj go (zostanie zapamiętany)</translation>
        </message>
    </context>
    <context>
        <name>InputField</name>
        <message>
            <source>monte_carlo</source>
            <translation>Monte Carlo</translation>
        </message>
        <message>
            <source>angle</source>
            <translation>kąt</translation>
        </message>
        <message>
            <source>gyro error</source>
            <translation>poprawka żyrokompasu</translation>
        </message>
        <message>
            <source>deviation</source>
            <translation>dewiacja</translation>
        </message>
        <message>
            <source>heading</source>
            <translation>kurs</translation>
        </message>
        <message>
            <source>lambda</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>tolerance</source>
            <translation>tolerancja</translation>
        </message>
        <message>
            <source>force</source>
            <translation>odczyt deflektora</translation>
        </message>
        <message>
            <source>coefficients</source>
            <translation>współczynniki</translation>
        </message>
        <message>
            <source>date</source>
            <translation>data</translation>
        </message>
        <message>
            <source>valid until</source>
            <translation>ważna do</translation>
        </message>
        <message>
            <source>body</source>
            <translation>ciało niebieskie</translation>
        </message>
        <message>
            <source>time</source>
            <translation>czas</translation>
        </message>
        <message>
            <source>compass bearing</source>
            <translation>namiar kompasowy</translation>
        </message>
        <message>
            <source>variation</source>
            <translation>deklinacja</translation>
        </message>
        <message>
            <source>position</source>
            <translation>pozycja</translation>
        </message>
        <message>
            <source>latitude</source>
            <translation>szerokość</translation>
        </message>
        <message>
            <source>azimuth</source>
            <translation>azymut</translation>
        </message>
        <message>
            <source>deviations</source>
            <translation>dewiacje</translation>
        </message>
        <message>
            <source>poisson</source>
            <translation>parametry Poissona</translation>
        </message>
        <message>
            <source>height</source>
            <translation>wysokość</translation>
        </message>
        <message>
            <source>year</source>
            <translation>rok</translation>
        </message>
        <message>
            <source>document</source>
            <translation>dokument</translation>
        </message>
        <message>
            <source>step</source>
            <translation>krok</translation>
        </message>
        <message>
            <source>NMEA</source>
            <translation>NMEA</translation>
        </message>
        <message>
            <source>longitude</source>
            <translation>długość</translation>
        </message>
        <message>
            <source>kind</source>
            <translation>rodzaj</translation>
        </message>
        <message>
            <source>status</source>
            <translation>stan</translation>
        </message>
        <message>
            <source>IMO number</source>
            <translation>numer IMO</translation>
        </message>
        <message>
            <source>vessel name</source>
            <translation>nazwa statku</translation>
        </message>
        <message>
            <source>compass position</source>
            <translation>miejsce kompasu</translation>
        </message>
        <message>
            <source>card kind</source>
            <translation>rodzaj tabeli dewiacji</translation>
        </message>
        <message>
            <source>residual tolerance</source>
            <translation>tolerancja dewiacji resztkowej</translation>
        </message>
        <message>
            <source>observed</source>
            <translation>czas obserwacji</translation>
        </message>
        <message>
            <source>source</source>
            <translation>źródło</translation>
        </message>
        <message>
            <source>compass heading</source>
            <translation>kurs kompasowy</translation>
        </message>
        <message>
            <source>transit</source>
            <translation>nabieżnik</translation>
        </message>
        <message>
            <source>object</source>
            <translation>odległy obiekt</translation>
        </message>
        <message>
            <source>gyro</source>
            <translation>żyrokompas</translation>
        </message>
        <message>
            <source>gnss</source>
            <translation>GNSS</translation>
        </message>
        <message>
            <source>direct</source>
            <translation>dewiacja (wpisana)</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>namiar ciała niebieskiego</translation>
        </message>
        <message>
            <source>true_bearing</source>
            <translation>namiar rzeczywisty</translation>
        </message>
        <message>
            <source>compass_bearing</source>
            <translation>namiar kompasowy</translation>
        </message>
        <message>
            <source>gyro_heading</source>
            <translation>kurs żyrokompasowy</translation>
        </message>
        <message>
            <source>gyro_error</source>
            <translation>poprawka żyrokompasu</translation>
        </message>
        <message>
            <source>compass_heading</source>
            <translation>kurs kompasowy</translation>
        </message>
        <message>
            <source>true_heading</source>
            <translation>kurs rzeczywisty</translation>
        </message>
        <message>
            <source>observations</source>
            <translation>obserwacje</translation>
        </message>
        <message>
            <source>shore_force</source>
            <translation>odczyt deflektora na lądzie</translation>
        </message>
        <message>
            <source>compass_deg</source>
            <translation>kurs kompasowy</translation>
        </message>
        <message>
            <source>deviation_deg</source>
            <translation>dewiacja</translation>
        </message>
        <message>
            <source>compass</source>
            <translation>kurs kompasowy</translation>
        </message>
        <message>
            <source>sigma</source>
            <translation>błędy przyrządów (σ)</translation>
        </message>
        <message>
            <source>Compass heading</source>
            <translation>Kurs kompasowy</translation>
        </message>
        <message>
            <source>Deviation</source>
            <translation>Dewiacja</translation>
        </message>
        <message>
            <source>True bearing (chart)</source>
            <translation>Namiar rzeczywisty (z mapy)</translation>
        </message>
        <message>
            <source>Variation</source>
            <translation>Deklinacja</translation>
        </message>
        <message>
            <source>Compass bearing</source>
            <translation>Namiar kompasowy</translation>
        </message>
        <message>
            <source>Gyro heading</source>
            <translation>Kurs żyrokompasowy</translation>
        </message>
        <message>
            <source>Gyro error</source>
            <translation>Poprawka żyrokompasu</translation>
        </message>
        <message>
            <source>True heading</source>
            <translation>Kurs rzeczywisty</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Odczyty deflektora</translation>
        </message>
        <message>
            <source>Body</source>
            <translation>Ciało niebieskie</translation>
        </message>
        <message>
            <source>Time (UTC)</source>
            <translation>Czas (UTC)</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Pozycja</translation>
        </message>
        <message>
            <source>deflector readings</source>
            <translation>odczyty deflektora</translation>
        </message>
        <message>
            <source>H (µT)</source>
            <translation>H (µT)</translation>
        </message>
        <message>
            <source>Z (µT)</source>
            <translation>Z (µT)</translation>
        </message>
        <message>
            <source>Dip (°)</source>
            <translation>Inklinacja (°)</translation>
        </message>
        <message>
            <source>Circuits</source>
            <translation>Obwody elektryczne</translation>
        </message>
        <message>
            <source>Remarks</source>
            <translation>Uwagi</translation>
        </message>
        <message>
            <source>Observer</source>
            <translation>Obserwator</translation>
        </message>
        <message>
            <source>Shore readings</source>
            <translation>Odczyty na lądzie</translation>
        </message>
        <message>
            <source>Adjuster</source>
            <translation>Kompensator</translation>
        </message>
        <message>
            <source>error of the deviation</source>
            <translation>błąd dewiacji</translation>
        </message>
        <message>
            <source>error of the force</source>
            <translation>błąd odczytu na statku</translation>
        </message>
        <message>
            <source>error of the shore</source>
            <translation>błąd odczytu na lądzie</translation>
        </message>
        <message>
            <source>error of the lambda</source>
            <translation>błąd λ</translation>
        </message>
        <message>
            <source>compass error book</source>
            <translation>rejestr poprawek kompasu</translation>
        </message>
        <message>
            <source>deflector ashore</source>
            <translation>deflektor na lądzie</translation>
        </message>
    </context>
    <context>
        <name>LambdaWizard</name>
        <message>
            <source>The deflector aboard</source>
            <translation>Deflektor na statku</translation>
        </message>
        <message>
            <source>On eight headings spread round the compass: the compass heading and the deflector's reading(s); the deviation if known (the card predicts it otherwise).</source>
            <translation>Na ośmiu kursach rozłożonych po całym horyzoncie: kurs kompasowy i odczyt(y) deflektora; dewiacja, jeśli znana (w przeciwnym razie z tabeli).</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Kurs kompasowy (°)</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Odczyty deflektora</translation>
        </message>
        <message>
            <source>Mean reading</source>
            <translation>Średni odczyt</translation>
        </message>
        <message>
            <source>Deviation (°)</source>
            <translation>Dewiacja (°)</translation>
        </message>
        <message>
            <source>Note</source>
            <translation>Uwaga</translation>
        </message>
        <message>
            <source>from the card</source>
            <translation>z tabeli</translation>
        </message>
        <message>
            <source>{done} of {needed} headings</source>
            <translation>{done} z {needed} kursów</translation>
        </message>
        <message>
            <source>λ from the deflector — {compass}</source>
            <translation>λ z deflektora — {compass}</translation>
        </message>
    </context>
    <context>
        <name>Log</name>
        <message numerus="yes">
            <source>%n compass(es)</source>
            <translation>
                <numerusform>%n kompas</numerusform>
                <numerusform>%n kompasy</numerusform>
                <numerusform>%n kompasów</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n card(s)</source>
            <translation>
                <numerusform>%n tabela</numerusform>
                <numerusform>%n tabele</numerusform>
                <numerusform>%n tabel</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n survey(s)</source>
            <translation>
                <numerusform>%n praca dewiacyjna</numerusform>
                <numerusform>%n prace dewiacyjne</numerusform>
                <numerusform>%n prac dewiacyjnych</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n observation(s)</source>
            <translation>
                <numerusform>%n obserwacja</numerusform>
                <numerusform>%n obserwacje</numerusform>
                <numerusform>%n obserwacji</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) of the compass error</source>
            <translation>
                <numerusform>%n kontrola poprawki kompasu</numerusform>
                <numerusform>%n kontrole poprawki kompasu</numerusform>
                <numerusform>%n kontroli poprawki kompasu</numerusform>
            </translation>
        </message>
        <message>
            <source>nothing recorded</source>
            <translation>brak zapisów</translation>
        </message>
        <message>
            <source>position left out ({error})</source>
            <translation>pozycję pominięto ({error})</translation>
        </message>
        <message>
            <source>time left out ({error})</source>
            <translation>czas pominięto ({error})</translation>
        </message>
        <message>
            <source>[damaged in the compass log: {problems}]</source>
            <translation>[uszkodzone w dzienniku kompasu: {problems}]</translation>
        </message>
        <message>
            <source>inputs left out ({error})</source>
            <translation>dane wejściowe pominięto ({error})</translation>
        </message>
        <message>
            <source>deflector readings left out ({error})</source>
            <translation>odczyty deflektora pominięto ({error})</translation>
        </message>
        <message>
            <source>shore reading left out ({error})</source>
            <translation>odczyt na lądzie pominięto ({error})</translation>
        </message>
        <message>
            <source>observer left out ({error})</source>
            <translation>obserwatora pominięto ({error})</translation>
        </message>
        <message>
            <source>note left out ({error})</source>
            <translation>uwagę pominięto ({error})</translation>
        </message>
        <message>
            <source>taken as typed ({error})</source>
            <translation>przyjęto jako wpisane ręcznie ({error})</translation>
        </message>
        <message>
            <source>excluded ({error})</source>
            <translation>wyłączono ({error})</translation>
        </message>
        <message>
            <source>(damaged in the compass log)</source>
            <translation>(uszkodzone w dzienniku kompasu)</translation>
        </message>
        <message>
            <source>a stored value cannot be read ({error})</source>
            <translation>nie można odczytać zapisanej wartości ({error})</translation>
        </message>
        <message>
            <source>the swing it was made from cannot be read ({error})</source>
            <translation>nie można odczytać wyznaczenia dewiacji, z którego powstała ({error})</translation>
        </message>
    </context>
    <context>
        <name>MagnetSetEditor</name>
        <message>
            <source>size, e.g. 10 cm</source>
            <translation>rozmiar, np. 10 cm</translation>
        </message>
        <message>
            <source>tray / distance below the card</source>
            <translation>gniazdo / odległość pod różą</translation>
        </message>
        <message>
            <source>number of magnets</source>
            <translation>liczba magnesów</translation>
        </message>
        <message>
            <source> magnets</source>
            <translation> szt.</translation>
        </message>
    </context>
    <context>
        <name>MainWindow</name>
        <message>
            <source>Compass deviation — compass log</source>
            <translation>Dewiacja kompasu — dziennik kompasu</translation>
        </message>
        <message>
            <source>&amp;Card</source>
            <translation>&amp;Tabela</translation>
        </message>
        <message>
            <source>&amp;History</source>
            <translation>&amp;Historia</translation>
        </message>
        <message>
            <source>&amp;Accuracy of an update</source>
            <translation>&amp;Dokładność aktualizacji</translation>
        </message>
        <message>
            <source>Compass error &amp;book</source>
            <translation>Rejestr &amp;poprawek</translation>
        </message>
        <message>
            <source>Converter</source>
            <translation>Przelicznik</translation>
        </message>
        <message>
            <source>Compass log: {folder}</source>
            <translation>Dziennik kompasu: {folder}</translation>
        </message>
        <message>
            <source>Not printed</source>
            <translation>Nie wydrukowano</translation>
        </message>
        <message>
            <source>&amp;File</source>
            <translation>&amp;Plik</translation>
        </message>
        <message>
            <source>&amp;Import card or survey…</source>
            <translation>&amp;Importuj tabelę lub prace…</translation>
        </message>
        <message>
            <source>&amp;Export card…</source>
            <translation>&amp;Eksportuj tabelę…</translation>
        </message>
        <message>
            <source>Export the card's &amp;survey…</source>
            <translation>Eksportuj &amp;prace tabeli…</translation>
        </message>
        <message>
            <source>&amp;Print card…</source>
            <translation>&amp;Drukuj tabelę…</translation>
        </message>
        <message>
            <source>Save card as P&amp;DF…</source>
            <translation>&amp;Zapisz tabelę jako PDF…</translation>
        </message>
        <message>
            <source>Print survey &amp;report…</source>
            <translation>Drukuj p&amp;rotokół prac…</translation>
        </message>
        <message>
            <source>Save survey report as PD&amp;F…</source>
            <translation>Zapisz protokół jako PD&amp;F…</translation>
        </message>
        <message>
            <source>Restore from &amp;backup…</source>
            <translation>Przywróć z &amp;kopii zapasowej…</translation>
        </message>
        <message>
            <source>Put a backup of the compass log back in its place</source>
            <translation>Przywróć kopię zapasową dziennika kompasu na jego miejsce</translation>
        </message>
        <message>
            <source>&amp;Quit</source>
            <translation>Zak&amp;ończ</translation>
        </message>
        <message>
            <source>&amp;Vessel</source>
            <translation>&amp;Statek</translation>
        </message>
        <message>
            <source>Add &amp;vessel…</source>
            <translation>Dodaj &amp;statek…</translation>
        </message>
        <message>
            <source>Add &amp;compass…</source>
            <translation>Dodaj &amp;kompas…</translation>
        </message>
        <message>
            <source>&amp;Edit…</source>
            <translation>&amp;Edytuj…</translation>
        </message>
        <message>
            <source>&amp;Delete…</source>
            <translation>&amp;Usuń…</translation>
        </message>
        <message>
            <source>&amp;Compass</source>
            <translation>&amp;Kompas</translation>
        </message>
        <message>
            <source>&amp;Full compensation…</source>
            <translation>&amp;Pełna kompensacja…</translation>
        </message>
        <message>
            <source>&amp;λ from the deflector…</source>
            <translation>&amp;λ z deflektora…</translation>
        </message>
        <message>
            <source>&amp;Single-heading update…</source>
            <translation>&amp;Aktualizacja na jednym kursie…</translation>
        </message>
        <message>
            <source>Procedures</source>
            <translation>Procedury</translation>
        </message>
        <message>
            <source>V&amp;iew</source>
            <translation>&amp;Widok</translation>
        </message>
        <message>
            <source>&amp;Day</source>
            <translation>&amp;Dzień</translation>
        </message>
        <message>
            <source>D&amp;usk</source>
            <translation>&amp;Zmierzch</translation>
        </message>
        <message>
            <source>&amp;Night</source>
            <translation>&amp;Noc</translation>
        </message>
        <message>
            <source>&amp;Tools</source>
            <translation>&amp;Narzędzia</translation>
        </message>
        <message>
            <source>&amp;Settings…</source>
            <translation>&amp;Ustawienia…</translation>
        </message>
        <message>
            <source>&amp;Heading feed…</source>
            <translation>Łącze &amp;NMEA…</translation>
        </message>
        <message>
            <source>&amp;Help</source>
            <translation>Pomo&amp;c</translation>
        </message>
        <message>
            <source>&amp;Manual</source>
            <translation>&amp;Instrukcja</translation>
        </message>
        <message>
            <source>The manual, at the part about what is on screen</source>
            <translation>Instrukcja, w części o tym, co jest na ekranie</translation>
        </message>
        <message>
            <source>&amp;About</source>
            <translation>&amp;O programie</translation>
        </message>
        <message>
            <source>Vessels and compasses</source>
            <translation>Statki i kompasy</translation>
        </message>
        <message>
            <source>No compass recorded for this vessel yet: add one with “Add compass”.</source>
            <translation>Ten statek nie ma jeszcze zapisanego kompasu: dodaj go poleceniem „Dodaj kompas”.</translation>
        </message>
        <message>
            <source>No card yet for this compass. Start a full compensation, or import a card.</source>
            <translation>Ten kompas nie ma jeszcze tabeli dewiacji. Rozpocznij pełną kompensację lub zaimportuj tabelę.</translation>
        </message>
        <message>
            <source>Compass error book</source>
            <translation>Rejestr poprawek kompasu</translation>
        </message>
        <message>
            <source>{vessel} — {compass}</source>
            <translation>{vessel} — {compass}</translation>
        </message>
        <message>
            <source>Not done</source>
            <translation>Nie wykonano</translation>
        </message>
        <message>
            <source>Add vessel</source>
            <translation>Dodaj statek</translation>
        </message>
        <message>
            <source>Add compass</source>
            <translation>Dodaj kompas</translation>
        </message>
        <message>
            <source>Edit vessel</source>
            <translation>Edytuj statek</translation>
        </message>
        <message>
            <source>Edit compass</source>
            <translation>Edytuj kompas</translation>
        </message>
        <message>
            <source>the vessel {name}</source>
            <translation>statek {name}</translation>
        </message>
        <message>
            <source>Import a card or a survey</source>
            <translation>Import tabeli lub prac</translation>
        </message>
        <message>
            <source>Cards and surveys (*.json);;All files (*)</source>
            <translation>Tabele i prace (*.json);;Wszystkie pliki (*)</translation>
        </message>
        <message>
            <source>Reading {name}…</source>
            <translation>Odczyt {name}…</translation>
        </message>
        <message>
            <source>Not imported</source>
            <translation>Nie zaimportowano</translation>
        </message>
        <message>
            <source>{error}

Nothing was changed in the compass log.</source>
            <translation>{error}

W dzienniku kompasu nic nie zmieniono.</translation>
        </message>
        <message>
            <source>Card of {date} added to {vessel}, {compass}.</source>
            <translation>Tabela z {date} dodana: {vessel}, {compass}.</translation>
        </message>
        <message>
            <source>Survey added to {vessel}, {compass}.</source>
            <translation>Prace dodane: {vessel}, {compass}.</translation>
        </message>
        <message>
            <source>Imported</source>
            <translation>Zaimportowano</translation>
        </message>
        <message>
            <source>Export the card</source>
            <translation>Eksport tabeli</translation>
        </message>
        <message>
            <source>Cards (*.json)</source>
            <translation>Tabele (*.json)</translation>
        </message>
        <message>
            <source>Card exported to {path}</source>
            <translation>Tabela wyeksportowana do {path}</translation>
        </message>
        <message>
            <source>Export the survey</source>
            <translation>Eksport prac</translation>
        </message>
        <message>
            <source>Surveys (*.json)</source>
            <translation>Prace (*.json)</translation>
        </message>
        <message>
            <source>Survey exported to {path}</source>
            <translation>Prace wyeksportowane do {path}</translation>
        </message>
        <message>
            <source>Finish or close the procedure first.</source>
            <translation>Najpierw zakończ lub zamknij procedurę.</translation>
        </message>
        <message>
            <source>Restore from backup</source>
            <translation>Przywracanie z kopii zapasowej</translation>
        </message>
        <message>
            <source>There is no backup of the compass log yet.</source>
            <translation>Nie ma jeszcze kopii zapasowej dziennika kompasu.</translation>
        </message>
        <message>
            <source>Restored {backup}.</source>
            <translation>Przywrócono: {backup}.</translation>
        </message>
        <message>
            <source>The log as it was is kept as {backup}.</source>
            <translation>Poprzedni dziennik zachowano jako {backup}.</translation>
        </message>
        <message>
            <source>New card issued on {date}.</source>
            <translation>Nowa tabela wydana {date}.</translation>
        </message>
        <message>
            <source>Not saved</source>
            <translation>Nie zapisano</translation>
        </message>
        <message>
            <source>PDF (*.pdf)</source>
            <translation>PDF (*.pdf)</translation>
        </message>
        <message>
            <source>Save the card as PDF</source>
            <translation>Zapisz tabelę jako PDF</translation>
        </message>
        <message>
            <source>Save the survey report as PDF</source>
            <translation>Zapisz protokół prac jako PDF</translation>
        </message>
        <message>
            <source>Accuracy of a single-heading update</source>
            <translation>Dokładność aktualizacji na jednym kursie</translation>
        </message>
        <message>
            <source>Save the error plot as PDF</source>
            <translation>Zapisz wykres błędów jako PDF</translation>
        </message>
        <message>
            <source>Save the compass error book as PDF</source>
            <translation>Zapisz rejestr poprawek kompasu jako PDF</translation>
        </message>
        <message>
            <source>New card from the book issued on {date} (B {b}, C {c}).</source>
            <translation>Nowa tabela z rejestru wydana {date} (B {b}, C {c}).</translation>
        </message>
        <message>
            <source>New card from the book</source>
            <translation>Nowa tabela z rejestru</translation>
        </message>
        <message>
            <source>Issue a new card with B {b} and C {c} as the book finds them?</source>
            <translation>Wydać nową tabelę z B {b} i C {c}, jak wyznacza je rejestr?</translation>
        </message>
        <message>
            <source>&amp;Issue the card</source>
            <translation>&amp;Wydaj tabelę</translation>
        </message>
        <message>
            <source>&amp;Not now</source>
            <translation>&amp;Nie teraz</translation>
        </message>
        <message>
            <source>card {number} of {date}</source>
            <translation>tabela {number} z {date}</translation>
        </message>
        <message>
            <source>About</source>
            <translation>O programie</translation>
        </message>
        <message>
            <source>&lt;b&gt;Compass deviation&lt;/b&gt; {version}&lt;br&gt;Exact deviation model, swings on any headings, λ from the deflector, and E. M. Lushnikov's single-heading update of B and C.&lt;br&gt;Deviation is easterly positive.</source>
            <translation>&lt;b&gt;Dewiacja kompasu&lt;/b&gt; {version}&lt;br&gt;Dokładny model dewiacji, wyznaczanie dewiacji na dowolnych kursach, λ z deflektora i aktualizacja B i C na jednym kursie metodą E. M. Łusznikowa.&lt;br&gt;Dewiacja wschodnia jest dodatnia.</translation>
        </message>
    </context>
    <context>
        <name>ManualWindow</name>
        <message>
            <source>Manual — Compass deviation</source>
            <translation>Instrukcja — Dewiacja kompasu</translation>
        </message>
        <message>
            <source>Find in the manual — Enter or F3: next, Shift+Enter: previous</source>
            <translation>Szukaj w instrukcji — Enter lub F3: dalej, Shift+Enter: wstecz</translation>
        </message>
        <message>
            <source>&amp;Find:</source>
            <translation>&amp;Szukaj:</translation>
        </message>
        <message>
            <source>&amp;Previous</source>
            <translation>&amp;Poprzednie</translation>
        </message>
        <message>
            <source>&amp;Next</source>
            <translation>&amp;Następne</translation>
        </message>
        <message>
            <source>not found</source>
            <translation>nie znaleziono</translation>
        </message>
    </context>
    <context>
        <name>Navigator</name>
        <message>
            <source>full compensation</source>
            <translation>pełna kompensacja</translation>
        </message>
        <message>
            <source>update on one heading</source>
            <translation>aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>λ</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>import</translation>
        </message>
        <message>
            <source>Standard compass</source>
            <translation>Kompas główny</translation>
        </message>
        <message>
            <source>Steering compass</source>
            <translation>Kompas sterowy</translation>
        </message>
        <message>
            <source>Spare compass</source>
            <translation>Kompas zapasowy</translation>
        </message>
        <message>
            <source>Card {number} · {date} · {kind}</source>
            <translation>Tabela {number} · {date} · {kind}</translation>
        </message>
        <message>
            <source>single-heading update</source>
            <translation>aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ z deflektora</translation>
        </message>
        <message>
            <source>Unfinished: {kind} of {started}</source>
            <translation>Niedokończone: {kind} z {started}</translation>
        </message>
        <message>
            <source>Not yet a card. Press Enter or double-click to resume it.</source>
            <translation>To jeszcze nie tabela. Naciśnij Enter lub kliknij dwukrotnie, aby wznowić.</translation>
        </message>
        <message>
            <source> (demo)</source>
            <translation> (przykład)</translation>
        </message>
    </context>
    <context>
        <name>Printing</name>
        <message>
            <source>the printer could not be opened</source>
            <translation>nie można otworzyć drukarki</translation>
        </message>
        <message>
            <source>Saved {path}</source>
            <translation>Zapisano: {path}</translation>
        </message>
        <message>
            <source>Making the PDF…</source>
            <translation>Tworzenie PDF…</translation>
        </message>
        <message>
            <source>Print preview</source>
            <translation>Podgląd wydruku</translation>
        </message>
        <message>
            <source>Preparing the pages…</source>
            <translation>Przygotowywanie stron…</translation>
        </message>
    </context>
    <context>
        <name>Procedures</name>
        <message>
            <source>binnacle secure and the lubber line on the fore-and-aft line</source>
            <translation>kolumna kompasowa zamocowana, kreska kursowa w płaszczyźnie symetrii</translation>
        </message>
        <message>
            <source>Flinders bar set (length recorded)</source>
            <translation>Pręt Flindersa ustawiony (długość zapisana)</translation>
        </message>
        <message>
            <source>spheres set and free of permanent magnetism</source>
            <translation>kule ustawione i bez magnetyzmu stałego</translation>
        </message>
        <message>
            <source>heeling magnet set</source>
            <translation>magnes przechyłowy ustawiony</translation>
        </message>
        <message>
            <source>ship upright, on an even keel</source>
            <translation>statek bez przechyłu i przegłębienia</translation>
        </message>
        <message>
            <source>no moving iron near the compass (cranes, derricks, boats, cargo)</source>
            <translation>przy kompasie brak ruchomego żelaza (dźwigi, bomy, łodzie, ładunek)</translation>
        </message>
    </context>
    <context>
        <name>ReadingsPage</name>
        <message>
            <source>The deflector ashore</source>
            <translation>Deflektor na lądzie</translation>
        </message>
        <message>
            <source>Read the deflector ashore, away from any iron, as many times as you like; the readings are averaged.</source>
            <translation>Odczytuj deflektor na lądzie, z dala od żelaza, dowolną liczbę razy; odczyty są uśredniane.</translation>
        </message>
        <message>
            <source>&amp;Add reading</source>
            <translation>&amp;Dodaj odczyt</translation>
        </message>
        <message>
            <source>Shore &amp;reading(s):</source>
            <translation>&amp;Odczyt(y) na lądzie:</translation>
        </message>
        <message>
            <source>Entered (time)</source>
            <translation>Wpisano (czas)</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Odczyty deflektora</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Nie zapisano: {reason}</translation>
        </message>
        <message numerus="yes">
            <source>Shore: mean {mean:.2f} of %n reading(s), spread {spread:.2f}.</source>
            <translation>
                <numerusform>Na lądzie: średnia {mean:.2f} z %n odczytu, rozrzut {spread:.2f}.</numerusform>
                <numerusform>Na lądzie: średnia {mean:.2f} z %n odczytów, rozrzut {spread:.2f}.</numerusform>
                <numerusform>Na lądzie: średnia {mean:.2f} z %n odczytów, rozrzut {spread:.2f}.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Shore: mean {mean:.2f} of %n reading(s).</source>
            <translation>
                <numerusform>Na lądzie: średnia {mean:.2f} z %n odczytu.</numerusform>
                <numerusform>Na lądzie: średnia {mean:.2f} z %n odczytów.</numerusform>
                <numerusform>Na lądzie: średnia {mean:.2f} z %n odczytów.</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Records</name>
        <message>
            <source>Standard compass</source>
            <translation>Kompas główny</translation>
        </message>
        <message>
            <source>Steering compass</source>
            <translation>Kompas sterowy</translation>
        </message>
        <message>
            <source>Spare compass</source>
            <translation>Kompas zapasowy</translation>
        </message>
        <message>
            <source>red end forward</source>
            <translation>czerwonym końcem na dziób</translation>
        </message>
        <message>
            <source>red end aft</source>
            <translation>czerwonym końcem na rufę</translation>
        </message>
        <message>
            <source>red end starboard</source>
            <translation>czerwonym końcem na prawą burtę</translation>
        </message>
        <message>
            <source>red end port</source>
            <translation>czerwonym końcem na lewą burtę</translation>
        </message>
        <message>
            <source>red end up</source>
            <translation>czerwonym końcem w górę</translation>
        </message>
        <message>
            <source>red end down</source>
            <translation>czerwonym końcem w dół</translation>
        </message>
        <message>
            <source>red end {direction}</source>
            <translation>czerwonym końcem: {direction}</translation>
        </message>
        <message>
            <source>{name}, S/N {serial}</source>
            <translation>{name}, nr fabr. {serial}</translation>
        </message>
        <message>
            <source>none</source>
            <translation>brak</translation>
        </message>
        <message>
            <source>Within tolerance: the card was off by at most {off:.1f}° (tolerance {tolerance:g}°); no adjustment.</source>
            <translation>W tolerancji: tabela odbiegała najwyżej o {off:.1f}° (tolerancja {tolerance:g}°); bez kompensacji.</translation>
        </message>
        <message>
            <source>B and C restored with the correctors (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°); the check observation confirms the card.</source>
            <translation>B i C przywrócone korektorami (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°); obserwacja kontrolna potwierdza tabelę.</translation>
        </message>
        <message>
            <source>B and C restored with the correctors (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°), NOT yet confirmed by a check observation: validity not extended.</source>
            <translation>B i C przywrócone korektorami (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°), jeszcze NIE potwierdzone obserwacją kontrolną: ważność nieprzedłużona.</translation>
        </message>
        <message>
            <source>THE COMPASS NEEDS ADJUSTING: the card in force was off by up to {off:.1f}° (tolerance {tolerance:g}°); the correctors were not moved, this table has B and C as found. Validity not extended.</source>
            <translation>KOMPAS WYMAGA KOMPENSACJI: obowiązująca tabela odbiegała o do {off:.1f}° (tolerancja {tolerance:g}°); korektorów nie przestawiano, tabela zawiera B i C jak wyznaczono. Ważność nieprzedłużona.</translation>
        </message>
        <message>
            <source>The check observation does NOT confirm the card: swing the ship. Validity not extended.</source>
            <translation>Obserwacja kontrolna NIE potwierdza tabeli: wyznacz dewiację na ośmiu kursach. Ważność nieprzedłużona.</translation>
        </message>
    </context>
    <context>
        <name>Recovery</name>
        <message>
            <source>The compass log {original} was damaged ({reason}). It was set aside as {damaged} in {folder}, nothing was deleted, and a new, empty compass log was started.</source>
            <translation>Dziennik kompasu {original} był uszkodzony ({reason}). Odłożono go jako {damaged} w {folder}, niczego nie usunięto i założono nowy, pusty dziennik kompasu.</translation>
        </message>
        <message>
            <source>{first} and {second}</source>
            <translation>{first} i {second}</translation>
        </message>
        <message>
            <source>The compass log {original} was damaged ({reason}). It was set aside as {damaged} (with {journals}) in {folder}, nothing was deleted, and a new, empty compass log was started.</source>
            <translation>Dziennik kompasu {original} był uszkodzony ({reason}). Odłożono go jako {damaged} (wraz z {journals}) w {folder}, niczego nie usunięto i założono nowy, pusty dziennik kompasu.</translation>
        </message>
    </context>
    <context>
        <name>SettingsDialog</name>
        <message>
            <source>Settings</source>
            <translation>Ustawienia</translation>
        </message>
        <message>
            <source>System language</source>
            <translation>Język systemu</translation>
        </message>
        <message>
            <source>decimal degrees (12.5°)</source>
            <translation>stopnie dziesiętne (12,5°)</translation>
        </message>
        <message>
            <source>degrees and minutes (12°30′)</source>
            <translation>stopnie i minuty (12°30′)</translation>
        </message>
        <message>
            <source>day</source>
            <translation>dzień</translation>
        </message>
        <message>
            <source>dusk</source>
            <translation>zmierzch</translation>
        </message>
        <message>
            <source>night</source>
            <translation>noc</translation>
        </message>
        <message>
            <source>A4</source>
            <translation>A4</translation>
        </message>
        <message>
            <source>Letter</source>
            <translation>Letter (USA)</translation>
        </message>
        <message>
            <source>off</source>
            <translation>wył.</translation>
        </message>
        <message>
            <source>UDP (the bridge network)</source>
            <translation>UDP (sieć mostka)</translation>
        </message>
        <message>
            <source>serial port</source>
            <translation>port szeregowy</translation>
        </message>
        <message>
            <source>on</source>
            <translation>wł.</translation>
        </message>
    </context>
    <context>
        <name>Shielding</name>
        <message>
            <source>the simplified formula (the mean of the readings) assumes eight evenly spread headings; these are {count} ({headings})</source>
            <translation>uproszczony wzór (średnia odczytów) zakłada osiem równomiernie rozłożonych kursów; tu jest ich {count} ({headings})</translation>
        </message>
        <message>
            <source>one heading gives λ but no estimate of its error</source>
            <translation>jeden kurs daje λ, ale nie ocenę jego błędu</translation>
        </message>
    </context>
    <context>
        <name>StateCheck</name>
        <message>
            <source>{what} is not a set of typed texts</source>
            <translation>{what}: to nie jest zbiór wpisanych tekstów</translation>
        </message>
        <message>
            <source>entries is not an object</source>
            <translation>wpisy (entries) nie są obiektem</translation>
        </message>
        <message>
            <source>the entry {prefix!r} has no known source</source>
            <translation>wpis {prefix!r} ma nieznane źródło</translation>
        </message>
        <message>
            <source>the entry {prefix!r}</source>
            <translation>wpis {prefix!r}</translation>
        </message>
        <message>
            <source>what the observations carry has no known source</source>
            <translation>dane przenoszone między obserwacjami mają nieznane źródło</translation>
        </message>
        <message>
            <source>what the observations carry</source>
            <translation>dane przenoszone między obserwacjami</translation>
        </message>
        <message>
            <source>the checklist is not a set of ticks</source>
            <translation>lista przygotowania nie jest zbiorem zaznaczeń</translation>
        </message>
        <message>
            <source>{what} is not a number</source>
            <translation>{what}: to nie jest liczba</translation>
        </message>
        <message>
            <source>{what} = {value!r} is out of range</source>
            <translation>{what} = {value!r}: poza dopuszczalnym zakresem</translation>
        </message>
        <message>
            <source>the running estimate is not a set of coefficients</source>
            <translation>bieżąca ocena nie jest zbiorem współczynników</translation>
        </message>
        <message>
            <source>estimate {name}</source>
            <translation>ocena {name}</translation>
        </message>
        <message>
            <source>Airy's steps are not a list of the sequence's steps</source>
            <translation>kroki sekwencji Airy'ego nie są listą jej kroków</translation>
        </message>
        <message>
            <source>Airy's step {step} is out of order</source>
            <translation>krok {step} sekwencji Airy'ego jest nie na swoim miejscu</translation>
        </message>
        <message>
            <source>the compass heading of step {step}</source>
            <translation>kurs kompasowy kroku {step}</translation>
        </message>
        <message>
            <source>the deviation of step {step}</source>
            <translation>dewiacja kroku {step}</translation>
        </message>
        <message>
            <source>step {step} does not say whether it was done</source>
            <translation>krok {step}: brak informacji, czy został wykonany</translation>
        </message>
        <message>
            <source>step {step} is unfinished but later steps follow</source>
            <translation>krok {step} nie jest zakończony, a po nim są następne</translation>
        </message>
        <message>
            <source>step {step} does not say whether the corrector moved</source>
            <translation>krok {step}: brak informacji, czy korektor przestawiono</translation>
        </message>
        <message>
            <source>the corrector positions of step {step} are not a record</source>
            <translation>położenie korektorów w kroku {step} nie jest rekordem</translation>
        </message>
        <message>
            <source>the corrector positions are not a record</source>
            <translation>położenie korektorów nie jest rekordem</translation>
        </message>
        <message>
            <source>the corrector positions cannot be read</source>
            <translation>nie można odczytać położenia korektorów</translation>
        </message>
        <message>
            <source>a yes/no value is not true or false</source>
            <translation>wartość tak/nie nie jest ani true, ani false</translation>
        </message>
        <message>
            <source>the typed fields</source>
            <translation>wpisane pola</translation>
        </message>
        <message>
            <source>no procedure is called {kind!r}</source>
            <translation>nie ma procedury {kind!r}</translation>
        </message>
        <message>
            <source>its saved state is not an object</source>
            <translation>jego zapisany stan nie jest obiektem</translation>
        </message>
        <message>
            <source>it was on a page {page!r} that this procedure does not have</source>
            <translation>była na stronie {page!r}, której ta procedura nie ma</translation>
        </message>
    </context>
    <context>
        <name>SurveyReport</name>
        <message>
            <source>full compensation</source>
            <translation>pełna kompensacja</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ z deflektora</translation>
        </message>
        <message>
            <source>single-heading update of B and C</source>
            <translation>aktualizacja B i C na jednym kursie</translation>
        </message>
        <message>
            <source>Airy</source>
            <translation>Airy</translation>
        </message>
        <message>
            <source>swing</source>
            <translation>kursy</translation>
        </message>
        <message>
            <source>shore</source>
            <translation>ląd</translation>
        </message>
        <message>
            <source>aboard</source>
            <translation>na statku</translation>
        </message>
        <message>
            <source>update</source>
            <translation>aktualizacja</translation>
        </message>
        <message>
            <source>check</source>
            <translation>kontrola</translation>
        </message>
        <message>
            <source>transit</source>
            <translation>nabieżnik</translation>
        </message>
        <message>
            <source>object</source>
            <translation>obiekt</translation>
        </message>
        <message>
            <source>gyro</source>
            <translation>żyro</translation>
        </message>
        <message>
            <source>gnss</source>
            <translation>GNSS</translation>
        </message>
        <message>
            <source>direct</source>
            <translation>bezpośr.</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>ciało nieb.</translation>
        </message>
        <message>
            <source>open</source>
            <translation>otwarte</translation>
        </message>
        <message>
            <source>finished</source>
            <translation>zakończone</translation>
        </message>
        <message>
            <source>abandoned</source>
            <translation>przerwane</translation>
        </message>
        <message>
            <source>Time</source>
            <translation>Czas</translation>
        </message>
        <message>
            <source>Phase</source>
            <translation>Etap</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>KK</translation>
        </message>
        <message>
            <source>Deviation</source>
            <translation>Dewiacja</translation>
        </message>
        <message>
            <source>From</source>
            <translation>Źródło</translation>
        </message>
        <message>
            <source>Reduction</source>
            <translation>Obliczenie</translation>
        </message>
        <message>
            <source>Deflector</source>
            <translation>Deflektor</translation>
        </message>
        <message>
            <source>Note</source>
            <translation>Uwaga</translation>
        </message>
        <message>
            <source>UTC, position</source>
            <translation>UTC, pozycja</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Pozycja</translation>
        </message>
        <message>
            <source>WITHDRAWN</source>
            <translation>WYCOFANE</translation>
        </message>
        <message>
            <source>{vessel} — {compass} — survey of {date}</source>
            <translation>{vessel} — {compass} — prace dewiacyjne z {date}</translation>
        </message>
        <message>
            <source>Compass survey report: {kind}</source>
            <translation>Protokół prac dewiacyjnych: {kind}</translation>
        </message>
        <message>
            <source>Vessel {name}</source>
            <translation>Statek {name}</translation>
        </message>
        <message>
            <source>, IMO {imo}</source>
            <translation>, IMO {imo}</translation>
        </message>
        <message>
            <source>, call sign {call_sign}</source>
            <translation>, sygnał wywoławczy {call_sign}</translation>
        </message>
        <message>
            <source>Started {started}, finished {finished}; status {status}. Place: {place}. Observer: {observer}.</source>
            <translation>Rozpoczęte {started}, zakończone {finished}; stan: {status}. Miejsce: {place}. Obserwator: {observer}.</translation>
        </message>
        <message>
            <source>Started {started}; status {status}. Place: {place}. Observer: {observer}.</source>
            <translation>Rozpoczęte {started}; stan: {status}. Miejsce: {place}. Obserwator: {observer}.</translation>
        </message>
        <message>
            <source>Observations as entered</source>
            <translation>Obserwacje w kolejności wpisania</translation>
        </message>
        <message>
            <source>Every observation in the order it was entered, with the source of the deviation and its reduction; withdrawn ones are kept and marked.</source>
            <translation>Wszystkie obserwacje w kolejności wpisania, ze źródłem dewiacji i jej obliczeniem; wycofane zachowano i oznaczono.</translation>
        </message>
        <message>
            <source>Entered: the time it was written into the log; UTC: the time it was observed.</source>
            <translation>Wpisano: czas zapisu w dzienniku; UTC: czas obserwacji.</translation>
        </message>
        <message>
            <source>Entered</source>
            <translation>Wpisano</translation>
        </message>
        <message>
            <source>Residual deviation of the card</source>
            <translation>Dewiacja resztkowa tabeli</translation>
        </message>
        <message>
            <source>The card issued</source>
            <translation>Wydana tabela dewiacji</translation>
        </message>
        <message>
            <source>Card {number} of {date}: on the next page.</source>
            <translation>Tabela nr {number} z {date}: na następnej stronie.</translation>
        </message>
        <message>
            <source>Card of {date}: on the next page.</source>
            <translation>Tabela z {date}: na następnej stronie.</translation>
        </message>
        <message>
            <source>Signatures</source>
            <translation>Podpisy</translation>
        </message>
        <message>
            <source>Conditions of the swing</source>
            <translation>Warunki wyznaczenia dewiacji</translation>
        </message>
        <message>
            <source>{position} (first observation)</source>
            <translation>{position} (pierwsza obserwacja)</translation>
        </message>
        <message>
            <source>{position} (first observation, {time})</source>
            <translation>{position} (pierwsza obserwacja, {time})</translation>
        </message>
        <message>
            <source>Preparation</source>
            <translation>Przygotowanie</translation>
        </message>
        <message>
            <source>Airy's sequence</source>
            <translation>Sekwencja Airy'ego</translation>
        </message>
        <message>
            <source>Skipped: the correctors were left as they were.</source>
            <translation>Pominięto: korektory pozostawiono bez zmian.</translation>
        </message>
        <message>
            <source>all</source>
            <translation>całą</translation>
        </message>
        <message>
            <source>half</source>
            <translation>połowę</translation>
        </message>
        <message>
            <source>not moved</source>
            <translation>nie przestawiono</translation>
        </message>
        <message>
            <source>set</source>
            <translation>ustawiono</translation>
        </message>
        <message>
            <source>under way</source>
            <translation>w toku</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>KM</translation>
        </message>
        <message>
            <source>Corrects</source>
            <translation>Kompensuje</translation>
        </message>
        <message>
            <source>Removes</source>
            <translation>Usuwa</translation>
        </message>
        <message>
            <source>Corrector</source>
            <translation>Korektor</translation>
        </message>
        <message>
            <source>Position after the step</source>
            <translation>Położenie po kroku</translation>
        </message>
        <message>
            <source>Fit of the residual swing</source>
            <translation>Dopasowanie dewiacji resztkowej</translation>
        </message>
        <message>
            <source>No residual swing was observed.</source>
            <translation>Nie wyznaczano dewiacji resztkowej.</translation>
        </message>
        <message>
            <source>The swing cannot be fitted: {error}.</source>
            <translation>Obserwacji nie można dopasować: {error}.</translation>
        </message>
        <message>
            <source>Exact</source>
            <translation>Dokładne</translation>
        </message>
        <message>
            <source>Std. error</source>
            <translation>Błąd śr.</translation>
        </message>
        <message>
            <source>Harmonics</source>
            <translation>Harmoniczne</translation>
        </message>
        <message>
            <source>Classical (8 headings)</source>
            <translation>Klasyczne (8 kursów)</translation>
        </message>
        <message>
            <source>λ = {lam:.4f}{std} from the deflector (shore {shore:.2f}); M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</source>
            <translation>λ = {lam:.4f}{std} z deflektora (na lądzie {shore:.2f}); M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</translation>
        </message>
        <message numerus="yes">
            <source>σ of one deviation {sigma:.2f}° (%n degrees of freedom).</source>
            <translation>
                <numerusform>σ pojedynczej dewiacji {sigma:.2f}° (%n stopień swobody).</numerusform>
                <numerusform>σ pojedynczej dewiacji {sigma:.2f}° (%n stopnie swobody).</numerusform>
                <numerusform>σ pojedynczej dewiacji {sigma:.2f}° (%n stopni swobody).</numerusform>
            </translation>
        </message>
        <message>
            <source>Observed</source>
            <translation>Obserw.</translation>
        </message>
        <message>
            <source>Fitted</source>
            <translation>Dopas.</translation>
        </message>
        <message>
            <source>Residual</source>
            <translation>Reszta</translation>
        </message>
        <message>
            <source>Standardised</source>
            <translation>Standaryz.</translation>
        </message>
        <message>
            <source>SUSPECT</source>
            <translation>PODEJRZANE</translation>
        </message>
        <message>
            <source>Not enough readings for λ.</source>
            <translation>Za mało odczytów do λ.</translation>
        </message>
        <message>
            <source>λ cannot be computed: {error}.</source>
            <translation>Nie można obliczyć λ: {error}.</translation>
        </message>
        <message>
            <source>λ exact (eq. 4) = {lam:.4f}{std}; by the seed's mean ΣH_k/(nH) = {mean:.4f} ({error:+.2f} %).</source>
            <translation>λ dokładny (wz. 4) = {lam:.4f}{std}; ze średniej ΣH_k/(nH) = {mean:.4f} ({error:+.2f} %).</translation>
        </message>
        <message>
            <source>Known well enough for single-heading updates (needs {needs:.1f} %).</source>
            <translation>Znany wystarczająco dokładnie do aktualizacji na jednym kursie (wymagane {needs:.1f} %).</translation>
        </message>
        <message>
            <source>NOT known well enough for single-heading updates (needs {needs:.1f} %).</source>
            <translation>Znany NIEwystarczająco dokładnie do aktualizacji na jednym kursie (wymagane {needs:.1f} %).</translation>
        </message>
        <message>
            <source>B and C on one heading</source>
            <translation>B i C na jednym kursie</translation>
        </message>
        <message>
            <source>The update was not finished.</source>
            <translation>Aktualizacji nie zakończono.</translation>
        </message>
        <message>
            <source>Found now</source>
            <translation>Wyznaczono</translation>
        </message>
        <message>
            <source>Δ = card − now</source>
            <translation>Δ = tabela − teraz</translation>
        </message>
    </context>
    <context>
        <name>Swing</name>
        <message>
            <source>λ = {value:.4f} is outside the usual {low:g}–{high:g}: check the shore reading (away from iron, the same deflector) and the readings aboard</source>
            <translation>λ = {value:.4f} poza zwykłym zakresem {low:g}–{high:g}: sprawdź odczyt na lądzie (z dala od żelaza, tym samym deflektorem) i odczyty na statku</translation>
        </message>
        <message>
            <source>the readings do not fit a deviation curve: they scatter {sigma:.2f}° where ±{expected:g}° is expected (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the 99 % limit). Check the deviations and deflector readings for a sign entered the wrong way (E/W), a mistyped compass heading, a reading taken before the ship steadied, or magnetism that changed during the swing (heel, a crane, cargo moved)</source>
            <translation>odczyty nie pasują do krzywej dewiacji: rozrzut {sigma:.2f}° przy oczekiwanych ±{expected:g}° (χ² = {chi2:.1f} przy {dof} stopniach swobody, poza granicą 99 %). Sprawdź dewiacje i odczyty deflektora: znak wpisany odwrotnie (E/W), literówkę w kursie kompasowym, odczyt przed ustaleniem się statku na kursie lub magnetyzm zmieniony w trakcie prac (przechył, dźwig, przesunięty ładunek)</translation>
        </message>
        <message>
            <source>the readings do not fit a deviation curve: they scatter {sigma:.2f}° where ±{expected:g}° is expected (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the 99 % limit). Check the deviations for a sign entered the wrong way (E/W), a mistyped compass heading, a reading taken before the ship steadied, or magnetism that changed during the swing (heel, a crane, cargo moved)</source>
            <translation>odczyty nie pasują do krzywej dewiacji: rozrzut {sigma:.2f}° przy oczekiwanych ±{expected:g}° (χ² = {chi2:.1f} przy {dof} stopniach swobody, poza granicą 99 %). Sprawdź dewiacje: znak wpisany odwrotnie (E/W), literówkę w kursie kompasowym, odczyt przed ustaleniem się statku na kursie lub magnetyzm zmieniony w trakcie prac (przechył, dźwig, przesunięty ładunek)</translation>
        </message>
        <message>
            <source>no observations between {start} and {end}: the curve there is not checked by any reading</source>
            <translation>brak obserwacji między {start} a {end}: krzywej nie sprawdza tam żaden odczyt</translation>
        </message>
        <message>
            <source>poor geometry: coefficient {name} is determined {factor:.1f} times worse than from {count} evenly spread headings</source>
            <translation>słaba geometria: współczynnik {name} jest wyznaczony {factor:.1f} razy gorzej niż z {count} równomiernie rozłożonych kursów</translation>
        </message>
        <message>
            <source>no redundancy: the readings determine the coefficients exactly and cannot be checked against each other; observe on more headings</source>
            <translation>brak nadmiarowości: odczyty wyznaczają współczynniki dokładnie i nie można ich sprawdzić wzajemnie; obserwuj na większej liczbie kursów</translation>
        </message>
        <message>
            <source>little redundancy: suspect readings are judged against the assumed ±{sigma:g}° only</source>
            <translation>mała nadmiarowość: podejrzane odczyty są oceniane tylko względem przyjętych ±{sigma:g}°</translation>
        </message>
        <message>
            <source>suspect reading on {heading}: observed {observed:+.1f}°, the curve through the others gives {fitted:+.1f}° ({score:.1f}σ); check it or observe again</source>
            <translation>podejrzany odczyt na KK {heading}: zaobserwowano {observed:+.1f}°, krzywa z pozostałych daje {fitted:+.1f}° ({score:.1f}σ); sprawdź go lub powtórz obserwację</translation>
        </message>
        <message>
            <source>residual deviation reaches {largest:+.1f}° near compass heading {heading}, beyond the {tolerance:g}° tolerance</source>
            <translation>dewiacja resztkowa sięga {largest:+.1f}° w pobliżu KK {heading}, poza tolerancją {tolerance:g}°</translation>
        </message>
        <message numerus="yes">
            <source>λ rests on deflector readings on only %n heading(s)</source>
            <translation>
                <numerusform>λ opiera się na odczytach deflektora tylko na %n kursie</numerusform>
                <numerusform>λ opiera się na odczytach deflektora tylko na %n kursach</numerusform>
                <numerusform>λ opiera się na odczytach deflektora tylko na %n kursach</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>UpdateWizard</name>
        <message>
            <source>Prefilled from the book's check of {utc}: check the values, they are from then.</source>
            <translation>Wypełniono z kontroli w rejestrze z {utc}: sprawdź wartości, pochodzą z tamtego czasu.</translation>
        </message>
        <message>
            <source>{c}: no change needed.</source>
            <translation>{c}: zmiana niepotrzebna.</translation>
        </message>
        <message>
            <source>&lt;b&gt;{c}: reduce by {amount}&lt;/b&gt; (Δ{c} = {delta}).</source>
            <translation>&lt;b&gt;{c}: zmniejsz o {amount}&lt;/b&gt; (Δ{c} = {delta}).</translation>
        </message>
        <message>
            <source>&lt;b&gt;{c}: increase by {amount}&lt;/b&gt; (Δ{c} = {delta}).</source>
            <translation>&lt;b&gt;{c}: zwiększ o {amount}&lt;/b&gt; (Δ{c} = {delta}).</translation>
        </message>
        <message>
            <source>With a corrector scale in degrees: lower its reading by {amount}.</source>
            <translation>Przy skali korektora w stopniach: zmniejsz jej wskazanie o {amount}.</translation>
        </message>
        <message>
            <source>With a corrector scale in degrees: raise its reading by {amount}.</source>
            <translation>Przy skali korektora w stopniach: zwiększ jej wskazanie o {amount}.</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the fore-and-aft magnets laid red end forward (raise them or add one), or weaken those laid red end aft (lower them or take one out).</source>
            <translation>Przy luźnych magnesach: wzmocnij magnesy wzdłużne ułożone czerwonym końcem na dziób (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na rufę (opuść je lub wyjmij jeden).</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the fore-and-aft magnets laid red end aft (raise them or add one), or weaken those laid red end forward (lower them or take one out).</source>
            <translation>Przy luźnych magnesach: wzmocnij magnesy wzdłużne ułożone czerwonym końcem na rufę (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na dziób (opuść je lub wyjmij jeden).</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the athwartship magnets laid red end to port (raise them or add one), or weaken those laid red end to starboard (lower them or take one out).</source>
            <translation>Przy luźnych magnesach: wzmocnij magnesy poprzeczne ułożone czerwonym końcem na lewą burtę (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na prawą burtę (opuść je lub wyjmij jeden).</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the athwartship magnets laid red end to starboard (raise them or add one), or weaken those laid red end to port (lower them or take one out).</source>
            <translation>Przy luźnych magnesach: wzmocnij magnesy poprzeczne ułożone czerwonym końcem na prawą burtę (podnieś je lub dodaj jeden) albo osłab ułożone czerwonym końcem na lewą burtę (opuść je lub wyjmij jeden).</translation>
        </message>
        <message>
            <source>Single-heading update — {compass}</source>
            <translation>Aktualizacja na jednym kursie — {compass}</translation>
        </message>
    </context>
    <context>
        <name>VesselDialog</name>
        <message>
            <source>Vessel</source>
            <translation>Statek</translation>
        </message>
        <message>
            <source>e.g. Nordic Star</source>
            <translation>np. Nordic Star</translation>
        </message>
        <message>
            <source>7 digits, e.g. 9074729</source>
            <translation>7 cyfr, np. 9074729</translation>
        </message>
        <message>
            <source>&amp;Name:</source>
            <translation>&amp;Nazwa:</translation>
        </message>
        <message>
            <source>&amp;IMO number:</source>
            <translation>Numer &amp;IMO:</translation>
        </message>
        <message>
            <source>&amp;Call sign:</source>
            <translation>Sygnał &amp;wywoławczy:</translation>
        </message>
        <message>
            <source>A vessel needs a name.</source>
            <translation>Statek musi mieć nazwę.</translation>
        </message>
        <message>
            <source>IMO number: {message}</source>
            <translation>Numer IMO: {message}</translation>
        </message>
    </context>
    <context>
        <name>Workspace</name>
        <message>
            <source>Converted from an old card's table of {headings} headings: the exact curve departs from it by at most {largest:.2f}° (at {heading}).</source>
            <translation>Przeliczono ze starej tabeli dewiacji na {headings} kursach: dokładna krzywa odbiega od niej najwyżej o {largest:.2f}° (na {heading}).</translation>
        </message>
        <message>
            <source>From the compass error book: {checks} of {span} (ids {ids}), B and C re-estimated (B {b} ± {std_b:.2f}°, C {c} ± {std_c:.2f}°); A, D, E and λ from card {number} of {issued}.</source>
            <translation>Z rejestru poprawek kompasu: {checks} z {span} (nr {ids}), B i C oszacowane ponownie (B {b} ± {std_b:.2f}°, C {c} ± {std_c:.2f}°); A, D, E i λ z tabeli {number} z {issued}.</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s)</source>
            <translation>
                <numerusform>%n kontrola</numerusform>
                <numerusform>%n kontrole</numerusform>
                <numerusform>%n kontroli</numerusform>
            </translation>
        </message>
        <message>
            <source>it cannot be resumed here, so it was imported as ended: {why}</source>
            <translation>nie można ich tu wznowić, więc zaimportowano je jako zakończone: {why}</translation>
        </message>
    </context>
    <context>
        <name>Writer</name>
        <message>
            <source>page {number} of {total}</source>
            <translation>str. {number} z {total}</translation>
        </message>
        <message>
            <source>{label}:</source>
            <translation>{label}:</translation>
        </message>
        <message>
            <source>Name: {name}</source>
            <translation>Nazwisko: {name}</translation>
        </message>
        <message>
            <source>Date:</source>
            <translation>Data:</translation>
        </message>
        <message>
            <source>Signature:</source>
            <translation>Podpis:</translation>
        </message>
    </context>
    <context>
        <name>_Adjust</name>
        <message>
            <source>Restore B and C</source>
            <translation>Przywrócenie B i C</translation>
        </message>
        <message>
            <source>Move the B and C correctors; the ship stays on the same heading.</source>
            <translation>Przestaw korektory B i C; statek pozostaje na tym samym kursie.</translation>
        </message>
        <message>
            <source>I &amp;moved the correctors as asked</source>
            <translation>Korektory &amp;przestawione zgodnie z poleceniem</translation>
        </message>
        <message>
            <source>I &amp;cannot move them now: a table with B and C as found (compass needs adjusting, validity not extended)</source>
            <translation>&amp;Nie mogę ich teraz przestawić: tabela z wyznaczonymi B i C (kompas wymaga kompensacji, ważność nieprzedłużona)</translation>
        </message>
        <message>
            <source>watch the compass: this corrector moves it most on this heading</source>
            <translation>obserwuj kompas: na tym kursie ten korektor porusza nim najbardziej</translation>
        </message>
        <message>
            <source>watch the deflector: on this heading this corrector moves the compass little</source>
            <translation>obserwuj deflektor: na tym kursie ten korektor niewiele porusza kompasem</translation>
        </message>
        <message>
            <source>First move the fore-and-aft (B) magnets until the compass reads &lt;b&gt;{compass}&lt;/b&gt; and the deflector about &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</source>
            <translation>Najpierw przesuwaj magnesy wzdłużne (B), aż kompas wskaże &lt;b&gt;{compass}&lt;/b&gt;, a deflektor około &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</translation>
        </message>
        <message>
            <source>Then move the athwartship (C) magnets until the compass reads &lt;b&gt;{compass}&lt;/b&gt; and the deflector about &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</source>
            <translation>Następnie przesuwaj magnesy poprzeczne (C), aż kompas wskaże &lt;b&gt;{compass}&lt;/b&gt;, a deflektor około &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</translation>
        </message>
        <message>
            <source>Move the athwartship (C) magnets until the compass reads &lt;b&gt;{compass}&lt;/b&gt; and the deflector about &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</source>
            <translation>Przesuwaj magnesy poprzeczne (C), aż kompas wskaże &lt;b&gt;{compass}&lt;/b&gt;, a deflektor około &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</translation>
        </message>
        <message>
            <source>Keep the ship steady on the same heading (magnetic {magnetic}): the compass now reads {compass}. When both are set it reads {final} and the deflector about {reading:.1f}; the deviation there is then the card's {deviation}.</source>
            <translation>Utrzymuj statek na tym samym kursie (magnetyczny {magnetic}): kompas wskazuje teraz {compass}. Gdy oba korektory są ustawione, wskaże {final}, a deflektor około {reading:.1f}; dewiacja na tym kursie będzie wtedy równa tabelarycznej {deviation}.</translation>
        </message>
    </context>
    <context>
        <name>_Airy</name>
        <message>
            <source>Airy's sequence</source>
            <translation>Sekwencja Airy'ego</translation>
        </message>
        <message>
            <source>On each heading: steady on the magnetic heading, observe, then move the corrector as asked.</source>
            <translation>Na każdym kursie: ustal się na kursie magnetycznym, wyznacz dewiację, potem przestaw korektor zgodnie z poleceniem.</translation>
        </message>
        <message>
            <source>&amp;Record the deviation</source>
            <translation>Zap&amp;isz dewiację</translation>
        </message>
        <message>
            <source>size and distance, e.g. 2 × 12 cm, 31 cm from the card</source>
            <translation>rozmiar i odległość, np. 2 × 12 cm, 31 cm od róży</translation>
        </message>
        <message>
            <source>Corrector &amp;set — next step</source>
            <translation>Korektor u&amp;stawiony — następny krok</translation>
        </message>
        <message>
            <source>Corrector &amp;not moved</source>
            <translation>Korektor &amp;nieprzestawiony</translation>
        </message>
        <message>
            <source>S&amp;kip the rest of the sequence</source>
            <translation>Pomiń resztę s&amp;ekwencji</translation>
        </message>
        <message>
            <source>Position of the corrector now</source>
            <translation>Obecne położenie korektora</translation>
        </message>
        <message>
            <source>Magnetic heading</source>
            <translation>Kurs magnetyczny</translation>
        </message>
        <message>
            <source>Observed deviation (°)</source>
            <translation>Zaobserwowana dewiacja (°)</translation>
        </message>
        <message>
            <source>Corrector</source>
            <translation>Korektor</translation>
        </message>
        <message>
            <source>Change (°)</source>
            <translation>Zmiana (°)</translation>
        </message>
        <message>
            <source>Set</source>
            <translation>Ustawiony</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Nie zapisano: {reason}</translation>
        </message>
        <message>
            <source>Airy's sequence is done. Next: the residual swing.</source>
            <translation>Sekwencja Airy'ego zakończona. Dalej: wyznaczenie dewiacji resztkowej.</translation>
        </message>
        <message>
            <source>Step {n} of {total}: steady on &lt;b&gt;magnetic {heading:03.0f}° ({name})&lt;/b&gt;. The {corrector} remove all of the deviation. Expected here: about {expected}.</source>
            <translation>Krok {n} z {total}: ustal się na &lt;b&gt;kursie magnetycznym {heading:03.0f}° ({name})&lt;/b&gt;. Korektor — {corrector} — usuwa całą dewiację. Oczekiwana tutaj: około {expected}.</translation>
        </message>
        <message>
            <source>Step {n} of {total}: steady on &lt;b&gt;magnetic {heading:03.0f}° ({name})&lt;/b&gt;. The {corrector} remove half of the deviation. Expected here: about {expected}.</source>
            <translation>Krok {n} z {total}: ustal się na &lt;b&gt;kursie magnetycznym {heading:03.0f}° ({name})&lt;/b&gt;. Korektor — {corrector} — usuwa połowę dewiacji. Oczekiwana tutaj: około {expected}.</translation>
        </message>
        <message>
            <source>Observed {observed} (compass {compass}). Remove all, {remove}, with the {corrector}: {advice}. Set it until the compass reads &lt;b&gt;{target}&lt;/b&gt;; then record the corrector's position.</source>
            <translation>Zaobserwowano {observed} (kompas {compass}). Usuń całą dewiację, {remove}; korektor — {corrector}: {advice}. Ustawiaj, aż kompas wskaże &lt;b&gt;{target}&lt;/b&gt;; potem zapisz położenie korektora.</translation>
        </message>
        <message>
            <source>Observed {observed} (compass {compass}). Remove half, {remove}, with the {corrector}: {advice}. Set it until the compass reads &lt;b&gt;{target}&lt;/b&gt;; then record the corrector's position.</source>
            <translation>Zaobserwowano {observed} (kompas {compass}). Usuń połowę dewiacji, {remove}; korektor — {corrector}: {advice}. Ustawiaj, aż kompas wskaże &lt;b&gt;{target}&lt;/b&gt;; potem zapisz położenie korektora.</translation>
        </message>
        <message>
            <source>not moved</source>
            <translation>nieprzestawiony</translation>
        </message>
        <message>
            <source>yes</source>
            <translation>tak</translation>
        </message>
    </context>
    <context>
        <name>_Check</name>
        <message>
            <source>Check observation (optional)</source>
            <translation>Obserwacja kontrolna (opcjonalnie)</translation>
        </message>
        <message>
            <source>Observe the deviation once more, on this or another heading, to confirm the card. Leave empty to skip.</source>
            <translation>Wyznacz dewiację jeszcze raz, na tym lub innym kursie, aby potwierdzić tabelę. Zostaw puste, aby pominąć.</translation>
        </message>
        <message>
            <source>The card expects {expected} there; observed {observed}.</source>
            <translation>Według tabeli tutaj {expected}; zaobserwowano {observed}.</translation>
        </message>
    </context>
    <context>
        <name>_Checklist</name>
        <message>
            <source>Preparation</source>
            <translation>Przygotowanie</translation>
        </message>
        <message>
            <source>Tick each when it is done.</source>
            <translation>Zaznacz każdy punkt po wykonaniu.</translation>
        </message>
        <message>
            <source>Binnacle secure, lubber line on the fore-and-aft line</source>
            <translation>Kolumna kompasowa zamocowana, kreska kursowa w płaszczyźnie symetrii</translation>
        </message>
        <message>
            <source>Flinders bar set (length recorded)</source>
            <translation>Pręt Flindersa ustawiony (długość zapisana)</translation>
        </message>
        <message>
            <source>Spheres set and free of permanent magnetism</source>
            <translation>Kule kompensacyjne ustawione i wolne od magnetyzmu stałego</translation>
        </message>
        <message>
            <source>Heeling magnet set</source>
            <translation>Magnes przechyłowy ustawiony</translation>
        </message>
        <message>
            <source>Ship upright, on an even keel</source>
            <translation>Statek bez przechyłu i przegłębienia</translation>
        </message>
        <message>
            <source>No moving iron near the compass (cranes, derricks, boats, cargo)</source>
            <translation>W pobliżu kompasu brak ruchomego żelaza (dźwigi, bomy, łodzie, ładunek)</translation>
        </message>
    </context>
    <context>
        <name>_Correctors</name>
        <message>
            <source>Final corrector positions</source>
            <translation>Końcowe położenie korektorów</translation>
        </message>
        <message>
            <source>As they are now: they go on the card.</source>
            <translation>Tak jak są teraz: trafią do tabeli.</translation>
        </message>
        <message>
            <source>length, e.g. 15 cm forward</source>
            <translation>długość, np. 15 cm na dziób</translation>
        </message>
        <message>
            <source>e.g. 1, red end up, 26 cm below the card</source>
            <translation>np. 1, czerwonym końcem do góry, 26 cm pod różą</translation>
        </message>
        <message>
            <source>Fore-and-aft magnets (&amp;B):</source>
            <translation>Magnesy wzdłużne (&amp;B):</translation>
        </message>
        <message>
            <source>Athwartship magnets (&amp;C):</source>
            <translation>Magnesy poprzeczne (&amp;C):</translation>
        </message>
        <message>
            <source>&amp;Spheres (D):</source>
            <translation>&amp;Kule (D):</translation>
        </message>
        <message>
            <source>&amp;Flinders bar:</source>
            <translation>Pręt &amp;Flindersa:</translation>
        </message>
        <message>
            <source>&amp;Heeling magnet:</source>
            <translation>Magnes p&amp;rzechyłowy:</translation>
        </message>
        <message>
            <source>N&amp;ote:</source>
            <translation>&amp;Uwaga:</translation>
        </message>
    </context>
    <context>
        <name>_Finish</name>
        <message>
            <source>The new card</source>
            <translation>Nowa tabela dewiacji</translation>
        </message>
        <message>
            <source>Finish issues the card; the previous one stays in the log.</source>
            <translation>„Zakończ” wydaje tabelę; poprzednia zostaje w dzienniku.</translation>
        </message>
        <message>
            <source>The card with λ</source>
            <translation>Tabela z λ</translation>
        </message>
        <message>
            <source>Finish stores λ on a new version of the compass's current card; the old one stays.</source>
            <translation>„Zakończ” zapisuje λ w nowej wersji bieżącej tabeli kompasu; stara zostaje.</translation>
        </message>
        <message>
            <source>The updated card</source>
            <translation>Zaktualizowana tabela</translation>
        </message>
        <message>
            <source>Finish makes a new card marked “updated on one heading”; the old card stays in the log.</source>
            <translation>„Zakończ” tworzy nową tabelę z oznaczeniem „zaktualizowana na jednym kursie”; stara tabela zostaje w dzienniku.</translation>
        </message>
        <message>
            <source>&lt;b&gt;The check does not confirm the card: swing the ship.&lt;/b&gt;</source>
            <translation>&lt;b&gt;Kontrola nie potwierdza tabeli: wyznacz dewiację na ośmiu kursach.&lt;/b&gt;</translation>
        </message>
    </context>
    <context>
        <name>_Fit</name>
        <message>
            <source>The coefficients</source>
            <translation>Współczynniki</translation>
        </message>
        <message>
            <source>The exact coefficients fitted to the residual swing, with their standard errors.</source>
            <translation>Dokładne współczynniki dopasowane do dewiacji resztkowej, z ich błędami średnimi.</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Kurs kompasowy (°)</translation>
        </message>
        <message>
            <source>Observed (°)</source>
            <translation>Zaobserwowana (°)</translation>
        </message>
        <message>
            <source>Fitted (°)</source>
            <translation>Dopasowana (°)</translation>
        </message>
        <message>
            <source>Residual (°)</source>
            <translation>Reszta (°)</translation>
        </message>
        <message>
            <source>Suspect</source>
            <translation>Podejrzany</translation>
        </message>
        <message>
            <source>Coefficient</source>
            <translation>Współczynnik</translation>
        </message>
        <message>
            <source>Exact (°)</source>
            <translation>Dokładny (°)</translation>
        </message>
        <message>
            <source>Standard error (°)</source>
            <translation>Błąd średni (°)</translation>
        </message>
        <message>
            <source>As an old card prints it (°)</source>
            <translation>Jak w starej tabeli (°)</translation>
        </message>
        <message>
            <source>λ = {lam:.4f}{std}; constants of the simplified formula: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}</source>
            <translation>λ = {lam:.4f}{std}; stałe wzoru uproszczonego: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}</translation>
        </message>
        <message>
            <source>⚠ The deflector was not read: the card carries over λ = {lam:.4f} from the card of {date}. If the spheres or the Flinders bar were moved, determine λ anew (Compass → λ from the deflector).</source>
            <translation>⚠ Deflektora nie odczytano: tabela przejmuje λ = {lam:.4f} z tabeli z {date}. Jeśli kule lub pręt Flindersa przestawiano, wyznacz λ na nowo (Kompas → λ z deflektora).</translation>
        </message>
        <message>
            <source>⚠ No λ: the deflector was not read, so the card will have no λ. Single-heading updates need it: determine it now (Back to the shore page and read the deflector with each heading), or later with Compass → λ from the deflector.</source>
            <translation>⚠ Brak λ: deflektora nie odczytano, więc tabela nie będzie miała λ. Jest on potrzebny do aktualizacji na jednym kursie: wyznacz go teraz („Wstecz” do strony lądu i odczytuj deflektor na każdym kursie) lub później: Kompas → λ z deflektora.</translation>
        </message>
        <message numerus="yes">
            <source>σ of one deviation {sigma:.2f}° (%n degree(s) of freedom)</source>
            <translation>
                <numerusform>σ pojedynczej dewiacji {sigma:.2f}° (%n stopień swobody)</numerusform>
                <numerusform>σ pojedynczej dewiacji {sigma:.2f}° (%n stopnie swobody)</numerusform>
                <numerusform>σ pojedynczej dewiacji {sigma:.2f}° (%n stopni swobody)</numerusform>
            </translation>
        </message>
        <message>
            <source>No warnings: the swing is well spread and every reading fits.</source>
            <translation>Brak ostrzeżeń: kursy są dobrze rozłożone i wszystkie obserwacje pasują.</translation>
        </message>
        <message>
            <source>suspect</source>
            <translation>podejrzany</translation>
        </message>
    </context>
    <context>
        <name>_Observation</name>
        <message>
            <source>The observation</source>
            <translation>Obserwacja</translation>
        </message>
        <message>
            <source>Steady on the heading; observe the deviation and read the deflector aboard.</source>
            <translation>Ustal się na kursie; wyznacz dewiację i odczytaj deflektor na statku.</translation>
        </message>
        <message>
            <source>The update's observation is the one on the heading the ship is on now: observe it, correct what differs (the time too, or empty it for now), and Next records it.</source>
            <translation>Obserwacja do aktualizacji to ta na kursie, którym statek idzie teraz: wykonaj ją, popraw to, co się różni (także czas, lub wyczyść go — wtedy „teraz”), a „Dalej” ją zapisze.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Errors of the instruments&lt;/b&gt; (for the expected error of B and C):</source>
            <translation>&lt;b&gt;Błędy przyrządów&lt;/b&gt; (do oczekiwanego błędu B i C):</translation>
        </message>
        <message>
            <source>Error of the deviation (°)</source>
            <translation>Błąd dewiacji (°)</translation>
        </message>
        <message>
            <source>Error of the deflector aboard (%)</source>
            <translation>Błąd deflektora na statku (%)</translation>
        </message>
        <message>
            <source>Error of the deflector ashore (%)</source>
            <translation>Błąd deflektora na lądzie (%)</translation>
        </message>
        <message>
            <source>Error of λ (%)</source>
            <translation>Błąd λ (%)</translation>
        </message>
    </context>
    <context>
        <name>_Result</name>
        <message>
            <source>λ</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>By the exact fit of the readings (with the deviations), and by the simplified formula: the mean of the readings aboard over the reading ashore.</source>
            <translation>Z dokładnego dopasowania odczytów (z dewiacjami) oraz ze wzoru uproszczonego: średni odczyt na statku podzielony przez odczyt na lądzie.</translation>
        </message>
        <message>
            <source>Compass heading</source>
            <translation>Kurs kompasowy</translation>
        </message>
        <message>
            <source>Deflector aboard / ashore</source>
            <translation>Deflektor: statek / ląd</translation>
        </message>
        <message>
            <source>&lt;b&gt;Known well enough&lt;/b&gt; for single-heading updates (better than {limit:.1f} %).</source>
            <translation>&lt;b&gt;Znany wystarczająco dokładnie&lt;/b&gt; do aktualizacji na jednym kursie (lepiej niż {limit:.1f} %).</translation>
        </message>
        <message>
            <source>&lt;b&gt;Not known well enough&lt;/b&gt; for single-heading updates (needs {limit:.1f} %): read the deflector again, more carefully, or on more headings.</source>
            <translation>&lt;b&gt;Znany niewystarczająco dokładnie&lt;/b&gt; do aktualizacji na jednym kursie (potrzeba {limit:.1f} %): odczytaj deflektor ponownie, staranniej lub na większej liczbie kursów.</translation>
        </message>
        <message>
            <source>Deflector ashore: {shore:.2f}, spread {s:.2f}</source>
            <translation>Deflektor na lądzie: {shore:.2f}, rozrzut {s:.2f}</translation>
        </message>
        <message>
            <source>Deflector ashore: {shore:.2f}</source>
            <translation>Deflektor na lądzie: {shore:.2f}</translation>
        </message>
        <message>
            <source>λ exact = &lt;b&gt;{lam:.4f}&lt;/b&gt;{std}</source>
            <translation>λ dokładnie = &lt;b&gt;{lam:.4f}&lt;/b&gt;{std}</translation>
        </message>
        <message>
            <source>λ by the simplified formula (mean aboard / ashore) = {mean:.4f} (differs by {diff:+.2f} %)</source>
            <translation>λ ze wzoru uproszczonego (średnia na statku / ląd) = {mean:.4f} (różni się o {diff:+.2f} %)</translation>
        </message>
        <message>
            <source>B and C found</source>
            <translation>Wyznaczone B i C</translation>
        </message>
        <message>
            <source>Exact, with the simplified formula beside it for comparison.</source>
            <translation>Dokładnie, a obok dla porównania — ze wzoru uproszczonego.</translation>
        </message>
        <message>
            <source>Solid: the card's deviation curve. Dashed: the curve with B and C as found now. The dot: the deviation observed.</source>
            <translation>Ciągła: krzywa dewiacji z tabeli. Przerywana: krzywa z wyznaczonymi teraz B i C. Punkt: zaobserwowana dewiacja.</translation>
        </message>
        <message>
            <source>Coefficient</source>
            <translation>Współczynnik</translation>
        </message>
        <message>
            <source>Found now, exact (°)</source>
            <translation>Wyznaczony teraz, dokładnie (°)</translation>
        </message>
        <message>
            <source>Simplified formula (°)</source>
            <translation>Wzór uproszczony (°)</translation>
        </message>
        <message>
            <source>Card (°)</source>
            <translation>Tabela (°)</translation>
        </message>
        <message>
            <source>Change = card − now (°)</source>
            <translation>Zmiana = tabela − teraz (°)</translation>
        </message>
        <message>
            <source>Expected error (°)</source>
            <translation>Oczekiwany błąd (°)</translation>
        </message>
        <message>
            <source>Expected error of the deviation after the update: ± {M:.2f}°. Deflector aboard / (λ × ashore) = {ratio:.4f}.</source>
            <translation>Oczekiwany błąd dewiacji po aktualizacji: ± {M:.2f}°. Deflektor na statku / (λ × ląd) = {ratio:.4f}.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Within tolerance:&lt;/b&gt; if nothing is moved the card is off by at most {change:.1f}° (tolerance {tol:g}°). No adjustment; unless a check observation contradicts it, the card's validity is extended.</source>
            <translation>&lt;b&gt;W granicach tolerancji:&lt;/b&gt; jeśli niczego się nie przestawi, tabela odbiega najwyżej o {change:.1f}° (tolerancja {tol:g}°). Bez kompensacji; jeśli obserwacja kontrolna temu nie przeczy, ważność tabeli zostaje przedłużona.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Beyond tolerance:&lt;/b&gt; the card is off by up to {change:.1f}° (tolerance {tol:g}°). Restore B and C with the correctors on the next page; the card's validity is extended only when a check observation confirms the restored card.</source>
            <translation>&lt;b&gt;Poza tolerancją:&lt;/b&gt; tabela odbiega do {change:.1f}° (tolerancja {tol:g}°). Przywróć B i C korektorami na następnej stronie; ważność tabeli zostaje przedłużona tylko wtedy, gdy obserwacja kontrolna potwierdzi przywróconą tabelę.</translation>
        </message>
        <message>
            <source> The change is within twice its own expected error: it may be measurement error — observe again (on another heading, or with better readings) before moving the correctors.</source>
            <translation> Zmiana mieści się w podwójnym własnym błędzie oczekiwanym: może to być błąd pomiaru — powtórz obserwację (na innym kursie lub z dokładniejszymi odczytami), zanim przestawisz korektory.</translation>
        </message>
    </context>
    <context>
        <name>_Shore</name>
        <message>
            <source>The deflector ashore</source>
            <translation>Deflektor na lądzie</translation>
        </message>
        <message>
            <source>Read the same deflector ashore, away from any iron. Several readings are averaged.</source>
            <translation>Odczytaj ten sam deflektor na lądzie, z dala od żelaza. Kilka odczytów jest uśrednianych.</translation>
        </message>
        <message>
            <source>Shore &amp;readings:</source>
            <translation>&amp;Odczyty na lądzie:</translation>
        </message>
    </context>
    <context>
        <name>_Start</name>
        <message>
            <source>Full compensation</source>
            <translation>Pełna kompensacja</translation>
        </message>
        <message>
            <source>All five coefficients: reduce the deviation with the correctors by Airy's sequence, swing for the residual deviation, issue the card.</source>
            <translation>Wszystkie pięć współczynników: zmniejszyć dewiację korektorami według sekwencji Airy'ego, wyznaczyć dewiację resztkową, wydać tabelę.</translation>
        </message>
        <message>
            <source>full</source>
            <translation>pełna kompensacja</translation>
        </message>
        <message>
            <source>update</source>
            <translation>aktualizacja na jednym kursie</translation>
        </message>
        <message>
            <source>lambda</source>
            <translation>λ z deflektora</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>import</translation>
        </message>
        <message>
            <source>Previous card: {date} ({kind}).</source>
            <translation>Poprzednia tabela: {date} ({kind}).</translation>
        </message>
        <message>
            <source>No previous card.</source>
            <translation>Brak poprzedniej tabeli.</translation>
        </message>
        <message>
            <source>&amp;Adjuster:</source>
            <translation>&amp;Kompensator:</translation>
        </message>
        <message>
            <source>swinging ground, roads</source>
            <translation>poligon dewiacyjny, reda</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ z deflektora</translation>
        </message>
        <message>
            <source>The shielding coefficient λ must be known to 0.8 % for single-heading updates.</source>
            <translation>Do aktualizacji na jednym kursie współczynnik ekranowania λ musi być znany z dokładnością 0,8 %.</translation>
        </message>
        <message>
            <source>not determined</source>
            <translation>niewyznaczony</translation>
        </message>
        <message>
            <source>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Card of {date}; λ now {lam}.</source>
            <translation>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Tabela z {date}; λ obecnie {lam}.</translation>
        </message>
        <message>
            <source>&amp;Observer:</source>
            <translation>&amp;Obserwator:</translation>
        </message>
        <message>
            <source>Single-heading update of B and C</source>
            <translation>Aktualizacja B i C na jednym kursie</translation>
        </message>
        <message>
            <source>Restore the card's B and C on whatever heading the ship is on, typically on the leading line leaving port.</source>
            <translation>Przywrócić tabelaryczne B i C na dowolnym kursie statku, zwykle na nabieżniku przy wyjściu z portu.</translation>
        </message>
        <message>
            <source>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Card of {date}: A {A}, D {D}, E {E}, λ {lam:.4f}; the card's B {B}, C {C}.&lt;br&gt;Constants of the simplified formula: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</source>
            <translation>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Tabela z {date}: A {A}, D {D}, E {E}, λ {lam:.4f}; tabelaryczne B {B}, C {C}.&lt;br&gt;Stałe wzoru uproszczonego: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</translation>
        </message>
        <message>
            <source>e.g. leading line 063°, Gdańsk outer port</source>
            <translation>np. nabieżnik 063°, Port Północny w Gdańsku</translation>
        </message>
        <message>
            <source>&amp;Place:</source>
            <translation>&amp;Miejsce:</translation>
        </message>
    </context>
    <context>
        <name>plots</name>
        <message>
            <source>Compass heading</source>
            <translation>Kurs kompasowy</translation>
        </message>
        <message>
            <source>Deviation, easterly +</source>
            <translation>Dewiacja, wschodnia +</translation>
        </message>
        <message>
            <source>Coefficient</source>
            <translation>Współczynnik</translation>
        </message>
        <message>
            <source>B, C by the compass error book</source>
            <translation>B, C z rejestru poprawek kompasu</translation>
        </message>
        <message numerus="yes">
            <source>card %n day(s) old</source>
            <translation>
                <numerusform>tabela ma %n dzień</numerusform>
                <numerusform>tabela ma %n dni</numerusform>
                <numerusform>tabela ma %n dni</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>settings</name>
        <message>
            <source>Step of the deviation table (degrees)</source>
            <translation>Krok tabeli dewiacji (stopnie)</translation>
        </message>
        <message>
            <source>Show angles as decimal degrees or degrees and minutes</source>
            <translation>Kąty: w stopniach dziesiętnych lub w stopniach i minutach</translation>
        </message>
        <message>
            <source>A card older than this many days is marked old</source>
            <translation>Tabela dewiacji starsza niż tyle dni jest oznaczana jako stara</translation>
        </message>
        <message>
            <source>Mark a coefficient that moved more than this between cards (degrees)</source>
            <translation>Oznaczaj współczynnik, który zmienił się między tabelami o więcej niż (stopnie)</translation>
        </message>
        <message>
            <source>Largest residual deviation of a compensated compass (degrees)</source>
            <translation>Największa dewiacja resztkowa skompensowanego kompasu (stopnie)</translation>
        </message>
        <message>
            <source>A single-heading update within this needs no adjustment (degrees)</source>
            <translation>Aktualizacja na jednym kursie w tych granicach nie wymaga kompensacji (stopnie)</translation>
        </message>
        <message>
            <source>An update that leaves the compass out of tolerance: valid this many days (0: the card's own expiry)</source>
            <translation>Aktualizacja, po której kompas jest poza tolerancją: ważna tyle dni (0: termin tabeli dewiacji)</translation>
        </message>
        <message>
            <source>Observer's or adjuster's name, put on new cards</source>
            <translation>Nazwisko obserwatora lub kompensatora na nowych tabelach dewiacji</translation>
        </message>
        <message>
            <source>Colours: day, dusk or night</source>
            <translation>Kolory: dzień, zmierzch lub noc</translation>
        </message>
        <message>
            <source>Paper size for printing</source>
            <translation>Format papieru do druku</translation>
        </message>
        <message>
            <source>Language of the program and of what it prints (empty: the system's)</source>
            <translation>Język programu i wydruków (puste: język systemu)</translation>
        </message>
        <message>
            <source>How long a new card is valid (days)</source>
            <translation>Ważność nowej tabeli dewiacji (dni)</translation>
        </message>
        <message>
            <source>Heading feed: off, UDP or a serial port</source>
            <translation>Łącze NMEA: wył., UDP lub port szeregowy</translation>
        </message>
        <message>
            <source>Heading feed: UDP port</source>
            <translation>Łącze NMEA: port UDP</translation>
        </message>
        <message>
            <source>Heading feed: address to listen on, or an IEC 61162-450 multicast group</source>
            <translation>Łącze NMEA: adres nasłuchu lub grupa multicast IEC 61162-450</translation>
        </message>
        <message>
            <source>Heading feed: serial port</source>
            <translation>Łącze NMEA: port szeregowy</translation>
        </message>
        <message>
            <source>Heading feed: baud rate (4800 for NMEA 0183, 38400 for high speed)</source>
            <translation>Łącze NMEA: szybkość, bod (4800 dla NMEA 0183, 38400 dla dużej szybkości)</translation>
        </message>
        <message>
            <source>Send the corrected heading (HDT from the magnetic compass)</source>
            <translation>Wysyłaj poprawiony kurs (HDT z kompasu magnetycznego)</translation>
        </message>
        <message>
            <source>Send the corrected heading to this address</source>
            <translation>Wysyłaj poprawiony kurs na ten adres</translation>
        </message>
        <message>
            <source>Send the corrected heading to this UDP port</source>
            <translation>Wysyłaj poprawiony kurs na ten port UDP</translation>
        </message>
    </context>
</TS>

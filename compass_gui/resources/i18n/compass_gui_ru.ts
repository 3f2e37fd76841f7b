<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU">
    <context>
        <name>AccuracyView</name>
        <message>
            <source>Check by &amp;Monte Carlo</source>
            <translation>Проверка методом &amp;Монте-Карло</translation>
        </message>
        <message>
            <source>Expected error of the deviation observed, in degrees</source>
            <translation>Ожидаемая ошибка наблюдённой девиации, в градусах</translation>
        </message>
        <message>
            <source>Expected error of a deflector reading aboard, in per cent</source>
            <translation>Ожидаемая ошибка отсчёта дефлектора на судне, в процентах</translation>
        </message>
        <message>
            <source>Expected error of the deflector reading ashore, in per cent</source>
            <translation>Ожидаемая ошибка отсчёта дефлектора на берегу, в процентах</translation>
        </message>
        <message>
            <source>How well λ is known, in per cent</source>
            <translation>С какой точностью известен λ, в процентах</translation>
        </message>
        <message>
            <source>&lt;b&gt;Your instruments&lt;/b&gt; — expected errors:</source>
            <translation>&lt;b&gt;Ваши приборы&lt;/b&gt; — ожидаемые ошибки:</translation>
        </message>
        <message>
            <source>Deviation &amp;observed:</source>
            <translation>Наблюдённая &amp;девиация:</translation>
        </message>
        <message>
            <source>Deflector a&amp;board:</source>
            <translation>Дефлектор на &amp;судне:</translation>
        </message>
        <message>
            <source>Deflector a&amp;shore:</source>
            <translation>Дефлектор на &amp;берегу:</translation>
        </message>
        <message>
            <source>λ &amp;known to:</source>
            <translation>λ &amp;известен с точностью:</translation>
        </message>
        <message>
            <source>T&amp;rials per heading:</source>
            <translation>&amp;Число испытаний на курс:</translation>
        </message>
        <message>
            <source>&amp;Print the plot…</source>
            <translation>&amp;Печать графика…</translation>
        </message>
        <message>
            <source>Save the plot as P&amp;DF…</source>
            <translation>Со&amp;хранить график в PDF…</translation>
        </message>
        <message>
            <source>The Monte Carlo check failed: {message}</source>
            <translation>Проверка методом Монте-Карло не удалась: {message}</translation>
        </message>
        <message>
            <source>Monte Carlo check of the expected errors of B and C</source>
            <translation>Проверка ожидаемых ошибок B и C методом Монте-Карло</translation>
        </message>
        <message>
            <source>Expected error of B: {b_low:.2f}° to {b_high:.2f}°, of C: {c_low:.2f}° to {c_high:.2f}°, depending on the heading.</source>
            <translation>Ожидаемая ошибка B: от {b_low:.2f}° до {b_high:.2f}°, C: от {c_low:.2f}° до {c_high:.2f}°, в зависимости от курса.</translation>
        </message>
        <message>
            <source>Combined expected error of B and C: {value:.2f}°.</source>
            <translation>Суммарная ожидаемая ошибка B и C: {value:.2f}°.</translation>
        </message>
        <message>
            <source>Best heading for an update with these instruments: {best}; worst: {worst} (the dashed lines).</source>
            <translation>Лучший курс для уточнения с этими приборами: {best}; худший: {worst} (штриховые линии).</translation>
        </message>
        <message>
            <source>The Monte Carlo check agrees within {gap:.3f}°.</source>
            <translation>Проверка методом Монте-Карло совпадает в пределах {gap:.3f}°.</translation>
        </message>
        <message>
            <source>Compass heading of the update</source>
            <translation>Компасный курс уточнения</translation>
        </message>
        <message>
            <source>Error of B and C</source>
            <translation>Ошибка B и C</translation>
        </message>
        <message>
            <source>expected error of B</source>
            <translation>ожидаемая ошибка B</translation>
        </message>
        <message>
            <source>expected error of C</source>
            <translation>ожидаемая ошибка C</translation>
        </message>
        <message>
            <source>error of B, simulated</source>
            <translation>ошибка B, моделирование</translation>
        </message>
        <message>
            <source>error of C, simulated</source>
            <translation>ошибка C, моделирование</translation>
        </message>
    </context>
    <context>
        <name>AutoChecks</name>
        <message>
            <source>waiting for the feed's headings</source>
            <translation>ожидание курсов от датчиков</translation>
        </message>
        <message>
            <source>no fresh true (HDT/THS) heading from the feed</source>
            <translation>нет свежего истинного курса (HDT/THS) от датчиков</translation>
        </message>
        <message>
            <source>no fresh magnetic (HDG/HDM) heading from the feed</source>
            <translation>нет свежего магнитного курса (HDG/HDM) от датчиков</translation>
        </message>
        <message>
            <source>heading steady for {covered:.0f} s; a check after {window:.0f} s</source>
            <translation>курс устойчив {covered:.0f} с; проверка через {window:.0f} с</translation>
        </message>
        <message>
            <source>waiting for a steady heading (turning more than {turn:g}° a minute)</source>
            <translation>ожидание устойчивого курса (поворот более {turn:g}° в минуту)</translation>
        </message>
        <message>
            <source>heading steady; next check in {minutes:.0f} min</source>
            <translation>курс устойчив; следующая проверка через {minutes:.0f} мин</translation>
        </message>
        <message>
            <source>no fresh position from the feed: the variation is not known</source>
            <translation>нет свежего места от датчиков: склонение неизвестно</translation>
        </message>
        <message>
            <source>no check: {error}</source>
            <translation>проверки нет: {error}</translation>
        </message>
        <message>
            <source>check recorded; next in {minutes:.0f} min</source>
            <translation>проверка записана; следующая через {minutes:.0f} мин</translation>
        </message>
    </context>
    <context>
        <name>Backup</name>
        <message>
            <source>the backup of {when}</source>
            <translation>резервная копия от {when}</translation>
        </message>
        <message numerus="yes">
            <source>%n card(s)</source>
            <translation>
                <numerusform>%n таблица</numerusform>
                <numerusform>%n таблицы</numerusform>
                <numerusform>%n таблиц</numerusform>
            </translation>
        </message>
        <message>
            <source>the backup of {when} ({cards})</source>
            <translation>резервная копия от {when} ({cards})</translation>
        </message>
        <message>
            <source>No backup was made at start: {error}</source>
            <translation>Резервная копия при запуске не создана: {error}</translation>
        </message>
    </context>
    <context>
        <name>BackupDialog</name>
        <message numerus="yes">
            <source>%n byte(s)</source>
            <translation>
                <numerusform>%n байт</numerusform>
                <numerusform>%n байта</numerusform>
                <numerusform>%n байт</numerusform>
            </translation>
        </message>
        <message>
            <source>{size:.0f} kB</source>
            <translation>{size:.0f} КБ</translation>
        </message>
        <message>
            <source>{size:.1f} MB</source>
            <translation>{size:.1f} МБ</translation>
        </message>
        <message>
            <source>Restore from backup</source>
            <translation>Восстановление из резервной копии</translation>
        </message>
        <message>
            <source>Choose the backup to put back in place of the compass log. The log as it is now is backed up first, so a restore can be undone by restoring that backup.</source>
            <translation>Выберите резервную копию, которая заменит журнал компаса. Текущий журнал сначала сохраняется в резервной копии, поэтому восстановление можно отменить, восстановив эту копию.</translation>
        </message>
        <message>
            <source>Taken</source>
            <translation>Создана</translation>
        </message>
        <message>
            <source>Size</source>
            <translation>Размер</translation>
        </message>
        <message>
            <source>Cards</source>
            <translation>Таблицы</translation>
        </message>
        <message>
            <source>Vessels</source>
            <translation>Суда</translation>
        </message>
        <message>
            <source>In {folder}</source>
            <translation>В папке {folder}</translation>
        </message>
        <message>
            <source>&amp;Restore…</source>
            <translation>&amp;Восстановить…</translation>
        </message>
        <message>
            <source>Replace the compass log with {backup}?

The log as it is now is backed up first: restoring that backup undoes this.</source>
            <translation>Заменить журнал компаса на {backup}?

Текущий журнал сначала сохраняется в резервной копии: её восстановление отменит замену.</translation>
        </message>
        <message>
            <source>Restore the latest backup, {backup}?</source>
            <translation>Восстановить последнюю резервную копию ({backup})?</translation>
        </message>
        <message>
            <source>There is no backup to restore.</source>
            <translation>Резервной копии для восстановления нет.</translation>
        </message>
        <message>
            <source>The compass log was damaged</source>
            <translation>Журнал компаса был повреждён</translation>
        </message>
    </context>
    <context>
        <name>Book</name>
        <message numerus="yes">
            <source>%n deflector reading(s) left out: the card has no λ; their deviations are used</source>
            <translation>
                <numerusform>%n отсчёт дефлектора не учтён: в таблице нет λ; их девиации использованы</numerusform>
                <numerusform>%n отсчёта дефлектора не учтены: в таблице нет λ; их девиации использованы</numerusform>
                <numerusform>%n отсчётов дефлектора не учтены: в таблице нет λ; их девиации использованы</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n deflector reading(s) left out: it has no shore reading; their deviations are used</source>
            <translation>
                <numerusform>%n отсчёт дефлектора не учтён: нет берегового отсчёта; их девиации использованы</numerusform>
                <numerusform>%n отсчёта дефлектора не учтены: нет берегового отсчёта; их девиации использованы</numerusform>
                <numerusform>%n отсчётов дефлектора не учтены: нет берегового отсчёта; их девиации использованы</numerusform>
            </translation>
        </message>
        <message>
            <source>{heading} (or {opposite})</source>
            <translation>{heading} (или {opposite})</translation>
        </message>
        <message>
            <source>on {headings}</source>
            <translation>на КК {headings}</translation>
        </message>
        <message>
            <source>between {low} and {high}</source>
            <translation>на КК от {low} до {high}</translation>
        </message>
        <message>
            <source>check the compass error on two headings about 90° apart (or on one with a deflector reading)</source>
            <translation>определите поправку компаса на двух курсах, различающихся примерно на 90° (или на одном — с отсчётом дефлектора)</translation>
        </message>
        <message>
            <source>check the compass error on two headings about 90° apart</source>
            <translation>определите поправку компаса на двух курсах, различающихся примерно на 90°</translation>
        </message>
        <message>
            <source>check on {heading} next</source>
            <translation>следующую проверку выполните на КК {heading}</translation>
        </message>
        <message>
            <source>the checks scatter {factor:.1f} times more than the instruments' errors allow (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the 99 % limit): the standard errors are scaled by it; look for a sign entered the wrong way (E/W), a mistyped heading, or A, D, E changed since the card (a swing is then due)</source>
            <translation>разброс проверок в {factor:.1f} раза больше, чем допускают ошибки приборов (χ² = {chi2:.1f} при {dof} степенях свободы, за пределом 99 %): стандартные ошибки увеличены соответственно; ищите неверно введённый знак (E/W), опечатку в курсе или изменение A, D, E после составления таблицы (тогда нужно определение девиации на восьми курсах)</translation>
        </message>
        <message>
            <source>Check on {heading} next: the checks {on} cannot separate B and C well (geometry {geometry:.1f}, more than {limit:g}); it would fix B and C to ±{std:.1f}°.</source>
            <translation>Следующую проверку выполните на КК {heading}: проверки {on} плохо разделяют B и C (геометрия {geometry:.1f}, больше {limit:g}); она определит B и C с точностью ±{std:.1f}°.</translation>
        </message>
        <message>
            <source>Check on {heading} next: the card may be off by more than the tolerance, not yet certainly; it would fix B and C to ±{std:.1f}°.</source>
            <translation>Следующую проверку выполните на КК {heading}: таблица, возможно, отличается больше допуска, но это ещё не наверняка; проверка определит B и C с точностью ±{std:.1f}°.</translation>
        </message>
        <message>
            <source>The check on {heading} at {time} lies {score:.1f}σ from the others: check it, or exclude it.</source>
            <translation>Проверка на КК {heading} в {time} отстоит от остальных на {score:.1f}σ: проверьте её или исключите.</translation>
        </message>
        <message>
            <source>B has moved {delta:+.1f}° ± {std:.1f}°</source>
            <translation>B изменился на {delta:+.1f}° ± {std:.1f}°</translation>
        </message>
        <message>
            <source>C has moved {delta:+.1f}° ± {std:.1f}°</source>
            <translation>C изменился на {delta:+.1f}° ± {std:.1f}°</translation>
        </message>
        <message>
            <source>B has moved {b:+.1f}° ± {b_std:.1f}° and C {c:+.1f}° ± {c_std:.1f}°</source>
            <translation>B изменился на {b:+.1f}° ± {b_std:.1f}°, а C — на {c:+.1f}° ± {c_std:.1f}°</translation>
        </message>
        <message numerus="yes">
            <source>No checks to use yet (%n excluded): {advice}</source>
            <translation>
                <numerusform>Пока нет проверок для расчёта (%n исключена): {advice}</numerusform>
                <numerusform>Пока нет проверок для расчёта (%n исключены): {advice}</numerusform>
                <numerusform>Пока нет проверок для расчёта (%n исключено): {advice}</numerusform>
            </translation>
        </message>
        <message>
            <source>No checks to use yet: {advice}</source>
            <translation>Пока нет проверок для расчёта: {advice}</translation>
        </message>
        <message>
            <source>Too few checks to fix B and C ({count}, {where}): {advice}</source>
            <translation>Слишком мало проверок, чтобы определить B и C ({count}, {where}): {advice}</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s)</source>
            <translation>
                <numerusform>%n проверка</numerusform>
                <numerusform>%n проверки</numerusform>
                <numerusform>%n проверок</numerusform>
            </translation>
        </message>
        <message>
            <source>tolerance {tolerance:g}°</source>
            <translation>допуск {tolerance:g}°</translation>
        </message>
        <message>
            <source>check on a heading about 90° from these</source>
            <translation>выполните проверку на курсе, отличающемся от этих примерно на 90°</translation>
        </message>
        <message>
            <source>Too few well-spread checks to fix B and C ({count}, {where}): {heading}</source>
            <translation>Слишком мало хорошо разнесённых проверок, чтобы определить B и C ({count}, {where}): {heading}</translation>
        </message>
        <message>
            <source>{moved} since the card: the card is off by up to {change:.1f}° ({tolerance}); restore B and C with the corrector magnets or issue a new card</source>
            <translation>{moved} с момента составления таблицы: таблица отличается до {change:.1f}° ({tolerance}); восстановите B и C магнитами-уничтожителями или выпишите новую таблицу</translation>
        </message>
        <message>
            <source>The card may be off by up to {change:.1f}° ± {std:.1f}° ({tolerance}), not yet certainly: check on {heading} next</source>
            <translation>Таблица, возможно, отличается до {change:.1f}° ± {std:.1f}° ({tolerance}), но это ещё не наверняка: следующую проверку выполните на КК {heading}</translation>
        </message>
        <message>
            <source>The card may be off by up to {change:.1f}° ± {std:.1f}° ({tolerance}), not yet certainly</source>
            <translation>Таблица, возможно, отличается до {change:.1f}° ± {std:.1f}° ({tolerance}), но это ещё не наверняка</translation>
        </message>
        <message numerus="yes">
            <source>The book agrees with the card (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° from %n check(s); the table would change by at most {change:.1f}°, {tolerance})</source>
            <translation>
                <numerusform>Журнал согласуется с таблицей (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° по %n проверке; таблица изменилась бы не более чем на {change:.1f}°, {tolerance})</numerusform>
                <numerusform>Журнал согласуется с таблицей (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° по %n проверкам; таблица изменилась бы не более чем на {change:.1f}°, {tolerance})</numerusform>
                <numerusform>Журнал согласуется с таблицей (B {B:+.1f}° ± {std_B:.1f}°, C {C:+.1f}° ± {std_C:.1f}° по %n проверкам; таблица изменилась бы не более чем на {change:.1f}°, {tolerance})</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>BookReport</name>
        <message>
            <source>EXCLUDED</source>
            <translation>ИСКЛЮЧЕНО</translation>
        </message>
        <message>
            <source>AUTO</source>
            <translation>АВТО</translation>
        </message>
        <message>
            <source>leading line</source>
            <translation>створ</translation>
        </message>
        <message>
            <source>distant object</source>
            <translation>ориентир</translation>
        </message>
        <message>
            <source>gyrocompass</source>
            <translation>гирокомпас</translation>
        </message>
        <message>
            <source>GNSS heading</source>
            <translation>курс по GNSS</translation>
        </message>
        <message>
            <source>deviation typed</source>
            <translation>введена вручную</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>светило</translation>
        </message>
        <message>
            <source>No.</source>
            <translation>№</translation>
        </message>
        <message>
            <source>Date
UTC</source>
            <translation>Дата
UTC</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Место</translation>
        </message>
        <message>
            <source>Course
compass</source>
            <translation>Курс
комп.</translation>
        </message>
        <message>
            <source>Observed
(bearing of)</source>
            <translation>Наблюдали
(пеленг на)</translation>
        </message>
        <message>
            <source>True</source>
            <translation>Истин.</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>Магн.</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>Компас</translation>
        </message>
        <message>
            <source>Varia-
tion</source>
            <translation>Скло-
нение</translation>
        </message>
        <message>
            <source>Compass
error</source>
            <translation>Поправ.
комп.</translation>
        </message>
        <message>
            <source>Devia-
tion</source>
            <translation>Деви-
ация</translation>
        </message>
        <message>
            <source>Card
dev.</source>
            <translation>Девиац.
табл.</translation>
        </message>
        <message>
            <source>Differ-
ence</source>
            <translation>Раз-
ность</translation>
        </message>
        <message>
            <source>Observer</source>
            <translation>Наблюдатель</translation>
        </message>
        <message>
            <source>Remarks</source>
            <translation>Примечания</translation>
        </message>
        <message>
            <source>celestial body</source>
            <translation>светило</translation>
        </message>
        <message>
            <source>alt. {altitude:.1f}°</source>
            <translation>выс. {altitude:.1f}°</translation>
        </message>
        <message>
            <source>gyro {heading}</source>
            <translation>ГК {heading}</translation>
        </message>
        <message>
            <source>error {error}</source>
            <translation>попр. {error}</translation>
        </message>
        <message>
            <source>gyro heading</source>
            <translation>курс по ГК</translation>
        </message>
        <message>
            <source>deflector {force:.1f} (ashore {shore:.1f})</source>
            <translation>дефлектор {force:.1f} (на берегу {shore:.1f})</translation>
        </message>
        <message>
            <source>deflector {force:.1f}</source>
            <translation>дефлектор {force:.1f}</translation>
        </message>
        <message>
            <source>full</source>
            <translation>полное уничтожение девиации</translation>
        </message>
        <message>
            <source>update</source>
            <translation>уточнение</translation>
        </message>
        <message>
            <source>lambda</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>импортирована</translation>
        </message>
        <message>
            <source>Card in force: none — the checks are printed without the card's deviation.</source>
            <translation>Действующая таблица девиации: нет — проверки напечатаны без девиации по таблице.</translation>
        </message>
        <message>
            <source>Card in force: card {number} of {date} ({kind})</source>
            <translation>Действующая таблица: № {number} от {date} ({kind})</translation>
        </message>
        <message>
            <source>Card in force: card of {date} ({kind})</source>
            <translation>Действующая таблица: от {date} ({kind})</translation>
        </message>
        <message>
            <source>, valid until {date}</source>
            <translation>, действительна до {date}</translation>
        </message>
        <message numerus="yes">
            <source>From %n check(s): B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (correlation {corr:+.2f}); since the card ΔB {dB}, ΔC {dC}; its table off by up to {change:.1f}° (tolerance {tolerance:g}°).</source>
            <translation>
                <numerusform>По %n проверке: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (корреляция {corr:+.2f}); с момента составления таблицы ΔB {dB}, ΔC {dC}; таблица расходится до {change:.1f}° (допуск {tolerance:g}°).</numerusform>
                <numerusform>По %n проверкам: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (корреляция {corr:+.2f}); с момента составления таблицы ΔB {dB}, ΔC {dC}; таблица расходится до {change:.1f}° (допуск {tolerance:g}°).</numerusform>
                <numerusform>По %n проверкам: B {B} ± {std_B:.2f}°, C {C} ± {std_C:.2f}° (корреляция {corr:+.2f}); с момента составления таблицы ΔB {dB}, ΔC {dC}; таблица расходится до {change:.1f}° (допуск {tolerance:g}°).</numerusform>
            </translation>
        </message>
        <message>
            <source>COMPASS ERROR BOOK</source>
            <translation>ЖУРНАЛ ПОПРАВОК КОМПАСА</translation>
        </message>
        <message>
            <source>page {number} of {total}</source>
            <translation>стр. {number} из {total}</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) of {first} to {last}</source>
            <translation>
                <numerusform>%n проверка с {first} по {last}</numerusform>
                <numerusform>%n проверки с {first} по {last}</numerusform>
                <numerusform>%n проверок с {first} по {last}</numerusform>
            </translation>
        </message>
        <message>
            <source>({excluded} excluded, {automatic} automatic)</source>
            <translation>(исключено {excluded}, автоматических {automatic})</translation>
        </message>
        <message>
            <source>No checks recorded.</source>
            <translation>Проверок нет.</translation>
        </message>
        <message>
            <source>Vessel: {vessel}</source>
            <translation>Судно: {vessel}</translation>
        </message>
        <message>
            <source>Compass: {compass}.   {span}</source>
            <translation>Компас: {compass}.   {span}</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) in the compass log cannot be read and are not printed here (kept in the log untouched).</source>
            <translation>
                <numerusform>%n проверка в журнале компаса не читается и здесь не напечатана (в журнале сохранена без изменений).</numerusform>
                <numerusform>%n проверки в журнале компаса не читаются и здесь не напечатаны (в журнале сохранены без изменений).</numerusform>
                <numerusform>%n проверок в журнале компаса не читаются и здесь не напечатаны (в журнале сохранены без изменений).</numerusform>
            </translation>
        </message>
        <message>
            <source>Verdict: {verdict}</source>
            <translation>Заключение: {verdict}</translation>
        </message>
        <message>
            <source>Compass error book — {vessel} — {compass}</source>
            <translation>Журнал поправок компаса — {vessel} — {compass}</translation>
        </message>
        <message>
            <source>No checks of the compass error recorded yet.</source>
            <translation>Проверок поправки компаса ещё нет.</translation>
        </message>
        <message>
            <source>Compass error = true − compass; deviation = magnetic − compass (E +, W −); variation E +. True, magnetic and compass: the bearing observed (body, leading line, object) or the heading (gyro, GNSS). Card dev.: the card in force at the compass course; difference = deviation − card. {auto}: recorded from the heading feed. {excluded} (struck through): kept in the book, left out of the estimate. compass_gui {version}.</source>
            <translation>Поправка компаса = истинный − компасный; девиация = магнитный − компасный (E +, W −); склонение E +. Истин., магн. и компас: наблюдённый пеленг (светило, створ, ориентир) или курс (ГК, GNSS). Девиац. табл.: девиация действующей таблицы на компасном курсе; разность = девиация − по таблице. {auto}: записано по данным датчика курса. {excluded} (зачёркнуто): сохранено в журнале, не учтено в оценке. compass_gui {version}.</translation>
        </message>
    </context>
    <context>
        <name>BookView</name>
        <message>
            <source>Time
(UTC)</source>
            <translation>Время
(UTC)</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Место</translation>
        </message>
        <message>
            <source>Compass
(°)</source>
            <translation>КК
(°)</translation>
        </message>
        <message>
            <source>From</source>
            <translation>Источник</translation>
        </message>
        <message>
            <source>Deviation
(°, E +)</source>
            <translation>Девиация
(°, E +)</translation>
        </message>
        <message>
            <source>Card
(°)</source>
            <translation>Таблица
(°)</translation>
        </message>
        <message>
            <source>Differ-
ence (°)</source>
            <translation>Разни-
ца (°)</translation>
        </message>
        <message>
            <source>Deflec-
tor</source>
            <translation>Дефлек-
тор</translation>
        </message>
        <message>
            <source>Mark</source>
            <translation>Отметка</translation>
        </message>
        <message>
            <source>Single-heading &amp;update…</source>
            <translation>&amp;Уточнение по одному курсу…</translation>
        </message>
        <message>
            <source>Restore B and C with the corrector magnets on one heading (the update wizard)</source>
            <translation>Восстановить B и C магнитами-уничтожителями на одном курсе (мастер уточнения)</translation>
        </message>
        <message>
            <source>&amp;New card from the book…</source>
            <translation>&amp;Новая таблица по журналу…</translation>
        </message>
        <message>
            <source>Issue a card with B and C as the book finds them (asks first)</source>
            <translation>Выпустить таблицу девиации с B и C, найденными по журналу поправок (сначала спросит)</translation>
        </message>
        <message>
            <source>&amp;Print…</source>
            <translation>&amp;Печать…</translation>
        </message>
        <message>
            <source>Save as P&amp;DF…</source>
            <translation>Сохранить в P&amp;DF…</translation>
        </message>
        <message>
            <source>The book's pages in the print preview</source>
            <translation>Страницы журнала поправок в предварительном просмотре</translation>
        </message>
        <message>
            <source>who observed (kept)</source>
            <translation>кто наблюдал (сохраняется)</translation>
        </message>
        <message>
            <source>ashore, e.g. 44.4 (kept)</source>
            <translation>на берегу, напр. 44,4 (сохраняется)</translation>
        </message>
        <message>
            <source>&amp;Record the check (Enter)</source>
            <translation>&amp;Записать проверку (Enter)</translation>
        </message>
        <message>
            <source>A check of the compass error</source>
            <translation>Проверка поправки компаса</translation>
        </message>
        <message>
            <source>Leave &amp;out of the estimate</source>
            <translation>&amp;Исключить из оценки</translation>
        </message>
        <message>
            <source>Record checks &amp;automatically (every {minutes:g} min on a steady heading)</source>
            <translation>Записывать проверки &amp;автоматически (каждые {minutes:g} мин на постоянном курсе)</translation>
        </message>
        <message>
            <source>From the feed's magnetic compass heading (HDG/HDM) and the gyro's true heading (HDT/THS), both fresh, with the variation of the World Magnetic Model at the feed's position: deviation = true − variation − compass</source>
            <translation>По свежим принятым курсам: компасному курсу магнитного компаса (HDG/HDM) и истинному курсу гирокомпаса (HDT/THS), со склонением по Мировой магнитной модели в принятом месте: девиация = ИК − склонение − КК</translation>
        </message>
        <message>
            <source>optional: 41.2 41.5</source>
            <translation>необязательно: 41,2 41,5</translation>
        </message>
        <message>
            <source>Deflector as&amp;hore:</source>
            <translation>Дефлектор на &amp;берегу:</translation>
        </message>
        <message>
            <source>O&amp;bserver:</source>
            <translation>Наб&amp;людатель:</translation>
        </message>
        <message>
            <source>The book cannot be read: {reason}</source>
            <translation>Не удаётся прочитать журнал поправок: {reason}</translation>
        </message>
        <message>
            <source>typed</source>
            <translation>вручную</translation>
        </message>
        <message>
            <source>transit</source>
            <translation>створ</translation>
        </message>
        <message>
            <source>object</source>
            <translation>ориентир</translation>
        </message>
        <message>
            <source>gyro</source>
            <translation>ГК</translation>
        </message>
        <message>
            <source>GNSS</source>
            <translation>GNSS</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>светило</translation>
        </message>
        <message>
            <source>auto</source>
            <translation>авто</translation>
        </message>
        <message>
            <source>out</source>
            <translation>искл.</translation>
        </message>
        <message>
            <source>Recorded automatically from the feed.</source>
            <translation>Записана автоматически по принятым данным.</translation>
        </message>
        <message>
            <source>Left out of the estimate.</source>
            <translation>Исключена из оценки.</translation>
        </message>
        <message>
            <source>{checks}, {used} in the estimate.</source>
            <translation>{checks}, в оценке: {used}.</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) in the book</source>
            <translation>
                <numerusform>%n проверка в журнале</numerusform>
                <numerusform>%n проверки в журнале</numerusform>
                <numerusform>%n проверок в журнале</numerusform>
            </translation>
        </message>
        <message>
            <source>No checks in the book yet.</source>
            <translation>В журнале пока нет проверок.</translation>
        </message>
        <message>
            <source>Take &amp;into the estimate</source>
            <translation>&amp;Включить в оценку</translation>
        </message>
        <message>
            <source>Choose a compass in the navigator to see its book.</source>
            <translation>Выберите компас в навигаторе, чтобы увидеть его журнал поправок.</translation>
        </message>
        <message>
            <source>No verdict yet: the book needs a card in force and checks since it.</source>
            <translation>Заключения пока нет: нужны действующая таблица девиации и проверки после её выпуска.</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Не записано: {reason}</translation>
        </message>
        <message>
            <source>Recorded: {deviation} on compass heading {heading}.</source>
            <translation>Записано: {deviation} на компасном курсе {heading}.</translation>
        </message>
        <message>
            <source>Not changed: {reason}</source>
            <translation>Не изменено: {reason}</translation>
        </message>
        <message>
            <source>Automatic checks need the feed's magnetic compass heading (HDG or HDM) and the gyro's (HDT or THS), both fresh (Tools → Heading feed…).</source>
            <translation>Для автоматических проверок нужны свежие принятые курсы магнитного компаса (HDG или HDM) и гирокомпаса (HDT или THS) (Сервис → Приём курса…).</translation>
        </message>
        <message>
            <source>Waiting for a steady heading…</source>
            <translation>Ожидание постоянного курса…</translation>
        </message>
        <message>
            <source>not recorded: {reason}</source>
            <translation>не записано: {reason}</translation>
        </message>
    </context>
    <context>
        <name>CardReport</name>
        <message>
            <source>Full compensation</source>
            <translation>Полное уничтожение девиации</translation>
        </message>
        <message>
            <source>Single-heading update</source>
            <translation>Уточнение по одному курсу</translation>
        </message>
        <message>
            <source>λ determined with the deflector</source>
            <translation>λ определён дефлектором</translation>
        </message>
        <message>
            <source>Card issued</source>
            <translation>Таблица выпущена</translation>
        </message>
        <message>
            <source>leading line</source>
            <translation>створ</translation>
        </message>
        <message>
            <source>distant object</source>
            <translation>удалённый ориентир</translation>
        </message>
        <message>
            <source>gyrocompass</source>
            <translation>гирокомпас</translation>
        </message>
        <message>
            <source>GNSS heading</source>
            <translation>курс по GNSS</translation>
        </message>
        <message>
            <source>direct</source>
            <translation>введена вручную</translation>
        </message>
        <message>
            <source>celestial bearing</source>
            <translation>пеленг светила</translation>
        </message>
        <message>
            <source>NOT ADJUSTED</source>
            <translation>ДЕВИАЦИЯ НЕ УНИЧТОЖЕНА</translation>
        </message>
        <message>
            <source>PROVISIONAL</source>
            <translation>ВРЕМЕННАЯ</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}° in use now; the card recorded none) on compass heading {heading}: BEYOND THE LIMIT</source>
            <translation>Наибольшая остаточная девиация {largest}° (допуск {limit:g}°, действующий сейчас; в таблице не записан) на КК {heading}: ВНЕ ДОПУСКА</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}° in use now; the card recorded none) on compass heading {heading}: within the limit</source>
            <translation>Наибольшая остаточная девиация {largest}° (допуск {limit:g}°, действующий сейчас; в таблице не записан) на КК {heading}: в допуске</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}°) on compass heading {heading}: BEYOND THE LIMIT</source>
            <translation>Наибольшая остаточная девиация {largest}° (допуск {limit:g}°) на КК {heading}: ВНЕ ДОПУСКА</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° (limit {limit:g}°) on compass heading {heading}: within the limit</source>
            <translation>Наибольшая остаточная девиация {largest}° (допуск {limit:g}°) на КК {heading}: в допуске</translation>
        </message>
        <message>
            <source>Off by up to {off:.1f}° (tolerance {tolerance:g}°); the correctors were not moved.</source>
            <translation>Расхождение до {off:.1f}° (допуск {tolerance:g}°); уничтожители не перемещались.</translation>
        </message>
        <message>
            <source>B and C restored, not yet confirmed by a check observation.</source>
            <translation>B и C восстановлены, контрольным наблюдением ещё не подтверждены.</translation>
        </message>
        <message>
            <source>The check observation contradicts this card: swing the ship.</source>
            <translation>Контрольное наблюдение противоречит таблице: определите девиацию на восьми курсах.</translation>
        </message>
        <message>
            <source>Largest residual deviation {largest}° exceeds the limit {limit:g}°.</source>
            <translation>Наибольшая остаточная девиация {largest}° превышает допуск {limit:g}°.</translation>
        </message>
        <message>
            <source>The compass needs adjusting.</source>
            <translation>Требуется уничтожение девиации.</translation>
        </message>
        <message>
            <source>none recorded</source>
            <translation>не записано</translation>
        </message>
        <message>
            <source>IMO {imo}</source>
            <translation>IMO {imo}</translation>
        </message>
        <message>
            <source>Call sign {call_sign}</source>
            <translation>Позывной {call_sign}</translation>
        </message>
        <message>
            <source>dip {dip:.1f}°</source>
            <translation>накл. {dip:.1f}°</translation>
        </message>
        <message>
            <source>Z {blank} µT or dip {blank}°</source>
            <translation>Z {blank} µT или накл. {blank}°</translation>
        </message>
        <message>
            <source>Position of the swing</source>
            <translation>Место определения</translation>
        </message>
        <message>
            <source>Earth's field there</source>
            <translation>Магнитное поле Земли</translation>
        </message>
        <message>
            <source>Variation used</source>
            <translation>Склонение</translation>
        </message>
        <message>
            <source>Deviation found by</source>
            <translation>Девиация определена</translation>
        </message>
        <message>
            <source>Circuits</source>
            <translation>Цепи</translation>
        </message>
        <message>
            <source>Changeable errors</source>
            <translation>Переменные погрешности</translation>
        </message>
        <message>
            <source>Notes</source>
            <translation>Примечания</translation>
        </message>
        <message>
            <source>Compass adjuster</source>
            <translation>Девиатор</translation>
        </message>
        <message>
            <source>Master</source>
            <translation>Капитан</translation>
        </message>
        <message>
            <source>, S/N {serial}</source>
            <translation>, зав. № {serial}</translation>
        </message>
        <message>
            <source>{made} by {observer}</source>
            <translation>{made}; выполнил {observer}</translation>
        </message>
        <message>
            <source>Single-heading update of card {number} of {date}</source>
            <translation>Уточнение по одному курсу таблицы № {number} от {date}</translation>
        </message>
        <message>
            <source>{made}: on compass heading {heading} deviation {deviation} ({source}), deflector {force:.1f} (ashore {shore:.1f}); B found {B}, C found {C}. {verdict}</source>
            <translation>{made}: на КК {heading} девиация {deviation} ({source}), дефлектор {force:.1f} (на берегу {shore:.1f}); найдено B {B}, C {C}. {verdict}</translation>
        </message>
        <message>
            <source>Valid until {date}</source>
            <translation>Действительна до {date}</translation>
        </message>
        <message>
            <source>Validity: as the adjuster decides</source>
            <translation>Срок действия: по решению девиатора</translation>
        </message>
        <message>
            <source>{valid} (validity extended by the update)</source>
            <translation>{valid} (срок продлён уточнением)</translation>
        </message>
        <message>
            <source>{valid} — NOT extended: THE COMPASS NEEDS ADJUSTING (off by up to {off:.1f}°, tolerance {tolerance:g}°)</source>
            <translation>{valid} — НЕ продлён: ТРЕБУЕТСЯ УНИЧТОЖЕНИЕ ДЕВИАЦИИ (расхождение до {off:.1f}°, допуск {tolerance:g}°)</translation>
        </message>
        <message>
            <source>{valid} — NOT extended by the update (see above)</source>
            <translation>{valid} — уточнением НЕ продлён (см. выше)</translation>
        </message>
        <message>
            <source>MAGNETIC COMPASS DEVIATION CARD — card {number}</source>
            <translation>ТАБЛИЦА ДЕВИАЦИИ МАГНИТНОГО КОМПАСА — № {number}</translation>
        </message>
        <message>
            <source>MAGNETIC COMPASS DEVIATION CARD</source>
            <translation>ТАБЛИЦА ДЕВИАЦИИ МАГНИТНОГО КОМПАСА</translation>
        </message>
        <message>
            <source>Place: {place}     Date: {date}</source>
            <translation>Место: {place}     Дата: {date}</translation>
        </message>
        <message>
            <source>not determined</source>
            <translation>не определён</translation>
        </message>
        <message>
            <source>Single-heading updates need λ: determine it with the deflector.</source>
            <translation>Для уточнения по одному курсу нужен λ: определите его дефлектором.</translation>
        </message>
        <message>
            <source>Fore-and-aft magnets (B)</source>
            <translation>Продольные магниты (B)</translation>
        </message>
        <message>
            <source>Athwartship magnets (C)</source>
            <translation>Поперечные магниты (C)</translation>
        </message>
        <message>
            <source>Spheres (D)</source>
            <translation>Шары (D)</translation>
        </message>
        <message>
            <source>Flinders bar</source>
            <translation>Брусок Флиндерса</translation>
        </message>
        <message>
            <source>Heeling magnet</source>
            <translation>Креновый магнит</translation>
        </message>
        <message>
            <source>… (continued in the compass log)</source>
            <translation>… (продолжение в журнале компаса)</translation>
        </message>
        <message>
            <source>{label}:</source>
            <translation>{label}:</translation>
        </message>
        <message>
            <source>Vessel:</source>
            <translation>Судно:</translation>
        </message>
        <message>
            <source>Compass:</source>
            <translation>Компас:</translation>
        </message>
        <message>
            <source>Coefficients A–E (harmonics of the curve)</source>
            <translation>Коэффициенты A–E (гармоники кривой)</translation>
        </message>
        <message>
            <source>exact: {coefficients}</source>
            <translation>точные: {coefficients}</translation>
        </message>
        <message>
            <source>Shielding coefficient λ = {lam}</source>
            <translation>Коэффициент экранирования λ = {lam}</translation>
        </message>
        <message>
            <source>Correctors</source>
            <translation>Уничтожители</translation>
        </message>
        <message>
            <source>Deviation by COMPASS heading</source>
            <translation>Девиация по КОМПАСНОМУ курсу</translation>
        </message>
        <message>
            <source>By MAGNETIC heading (course to steer)</source>
            <translation>По МАГНИТНОМУ курсу (курс для рулевого)</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>КК</translation>
        </message>
        <message>
            <source>Dev.</source>
            <translation>δ</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>МК</translation>
        </message>
        <message>
            <source>Deviation E easterly (+), W westerly (−): magnetic = compass + deviation. Exact deviation model; compass_gui {version}.</source>
            <translation>Девиация E восточная (+), W западная (−): МК = КК + девиация. Точная модель девиации; compass_gui {version}.</translation>
        </message>
        <message>
            <source>deviation from the card's coefficients</source>
            <translation>девиация по коэффициентам таблицы</translation>
        </message>
        <message>
            <source>observed before the update</source>
            <translation>наблюдено до уточнения</translation>
        </message>
        <message>
            <source>observed</source>
            <translation>наблюдено</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Компасный курс (°)</translation>
        </message>
        <message>
            <source>Deviation (°)</source>
            <translation>Девиация (°)</translation>
        </message>
    </context>
    <context>
        <name>CardView</name>
        <message>
            <source>full compensation</source>
            <translation>полное уничтожение девиации</translation>
        </message>
        <message>
            <source>single-heading update</source>
            <translation>уточнение по одному курсу</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ по дефлектору</translation>
        </message>
        <message>
            <source>No card yet for this compass. Start a full compensation, or import a card.</source>
            <translation>Для этого компаса ещё нет таблицы девиации. Начните полное уничтожение девиации или импортируйте таблицу.</translation>
        </message>
        <message>
            <source>Exact (°)</source>
            <translation>Точные (°)</translation>
        </message>
        <message>
            <source>Harmonics (°)</source>
            <translation>Гармоники (°)</translation>
        </message>
        <message>
            <source>Exact coefficients of the deviation model, in degrees, and the harmonics of the curve that old cards print</source>
            <translation>Точные коэффициенты модели девиации в градусах и гармоники кривой, которые печатают старые таблицы</translation>
        </message>
        <message>
            <source>Constants M, N, U, V of the simplified single-heading formula</source>
            <translation>Постоянные M, N, U, V упрощённой формулы уточнения по одному курсу</translation>
        </message>
        <message>
            <source>Coefficients</source>
            <translation>Коэффициенты</translation>
        </message>
        <message>
            <source>Shielding factor λ:</source>
            <translation>Коэффициент экранирования λ:</translation>
        </message>
        <message>
            <source>Simplified formula:</source>
            <translation>Упрощённая формула:</translation>
        </message>
        <message>
            <source>Correctors</source>
            <translation>Уничтожители</translation>
        </message>
        <message>
            <source>Fore-and-aft magnets (B):</source>
            <translation>Продольные магниты (B):</translation>
        </message>
        <message>
            <source>Athwartship magnets (C):</source>
            <translation>Поперечные магниты (C):</translation>
        </message>
        <message>
            <source>Spheres (D):</source>
            <translation>Шары (D):</translation>
        </message>
        <message>
            <source>Flinders bar:</source>
            <translation>Брусок Флиндерса:</translation>
        </message>
        <message>
            <source>Heeling magnet:</source>
            <translation>Креновый магнит:</translation>
        </message>
        <message>
            <source>Single-heading update</source>
            <translation>Уточнение по одному курсу</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>КК</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>МК</translation>
        </message>
        <message>
            <source>every 10° with 045, 135, …</source>
            <translation>через 10° и 045, 135, …</translation>
        </message>
        <message>
            <source>every 15°</source>
            <translation>через 15°</translation>
        </message>
        <message>
            <source>&lt;b&gt;By compass heading&lt;/b&gt; — residual deviation</source>
            <translation>&lt;b&gt;По компасному курсу&lt;/b&gt; — остаточная девиация</translation>
        </message>
        <message>
            <source>&lt;b&gt;By magnetic heading&lt;/b&gt; — for the course to steer</source>
            <translation>&lt;b&gt;По магнитному курсу&lt;/b&gt; — для курса, которым править</translation>
        </message>
        <message>
            <source>&amp;Table step:</source>
            <translation>&amp;Шаг таблицы:</translation>
        </message>
        <message>
            <source>not determined (needed for single-heading updates)</source>
            <translation>не определён (нужен для уточнения по одному курсу)</translation>
        </message>
        <message>
            <source>M {m:+.2f}°, N {n:.4f}, U {u:+.2f}°, V {v:.4f}</source>
            <translation>M {m:+.2f}°; N {n:.4f}; U {u:+.2f}°; V {v:.4f}</translation>
        </message>
        <message>
            <source>Compass error book: {message}</source>
            <translation>Журнал поправок компаса: {message}</translation>
        </message>
        <message>
            <source>Unfinished: {what} of {started}, not yet a card.</source>
            <translation>Не завершено: {what} от {started}, таблица ещё не выпущена.</translation>
        </message>
        <message>
            <source>&amp;Resume</source>
            <translation>&amp;Продолжить</translation>
        </message>
        <message>
            <source>Resume</source>
            <translation>Продолжить</translation>
        </message>
        <message>
            <source>Go on with this survey where it was left</source>
            <translation>Продолжить эти работы с того места, где они были прерваны</translation>
        </message>
        <message>
            <source>Full compensation</source>
            <translation>Полное уничтожение девиации</translation>
        </message>
        <message>
            <source>λ determined with the deflector</source>
            <translation>λ определён дефлектором</translation>
        </message>
        <message>
            <source>Imported card</source>
            <translation>Импортированная таблица</translation>
        </message>
        <message>
            <source>Card {number}: {kind}</source>
            <translation>Таблица {number}: {kind}</translation>
        </message>
        <message>
            <source>of card {number} of {date}</source>
            <translation>таблицы {number} от {date}</translation>
        </message>
        <message>
            <source>issued {date}</source>
            <translation>выпущена {date}</translation>
        </message>
        <message>
            <source>by {name}</source>
            <translation>составил {name}</translation>
        </message>
        <message>
            <source>at {place}</source>
            <translation>место: {place}</translation>
        </message>
        <message>
            <source>(demonstration data)</source>
            <translation>(демонстрационные данные)</translation>
        </message>
        <message>
            <source>Superseded by a newer card; kept for the record.</source>
            <translation>Заменена более новой таблицей; хранится для учёта.</translation>
        </message>
        <message numerus="yes">
            <source>Valid until {date}: expired %n day(s) ago.</source>
            <translation>
                <numerusform>Действительна до {date}: срок истёк %n день назад.</numerusform>
                <numerusform>Действительна до {date}: срок истёк %n дня назад.</numerusform>
                <numerusform>Действительна до {date}: срок истёк %n дней назад.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Valid until {date} (%n day(s) left).</source>
            <translation>
                <numerusform>Действительна до {date} (остался %n день).</numerusform>
                <numerusform>Действительна до {date} (осталось %n дня).</numerusform>
                <numerusform>Действительна до {date} (осталось %n дней).</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>The card is %n day(s) old (limit {limit}).</source>
            <translation>
                <numerusform>Таблице %n день (предел {limit}).</numerusform>
                <numerusform>Таблице %n дня (предел {limit}).</numerusform>
                <numerusform>Таблице %n дней (предел {limit}).</numerusform>
            </translation>
        </message>
        <message>
            <source>The update did not extend the validity: see below.</source>
            <translation>Уточнение не продлило срок действия: см. ниже.</translation>
        </message>
        <message>
            <source>The compass needs adjusting: the update found the card off by up to {off} (tolerance {tol}); the validity is not extended.</source>
            <translation>Требуется уничтожение девиации: уточнение показало расхождение с таблицей до {off} (допуск {tol}); срок действия не продлён.</translation>
        </message>
        <message>
            <source>No λ on this card: a single-heading update needs it. Determine it with the deflector (Compass → λ from the deflector).</source>
            <translation>В таблице нет λ, а он нужен для уточнения по одному курсу. Определите его дефлектором (Компас → λ по дефлектору).</translation>
        </message>
        <message>
            <source>none recorded</source>
            <translation>не записано</translation>
        </message>
        <message>
            <source>Within tolerance: the card was off by at most {off} (tolerance {tol}); no adjustment. The card's validity is extended.</source>
            <translation>В пределах допуска: расхождение с таблицей не более {off} (допуск {tol}); уничтожение девиации не требуется. Срок действия таблицы продлён.</translation>
        </message>
        <message>
            <source>B and C were restored with the corrector magnets and a check observation confirms the card; its validity is extended.</source>
            <translation>B и C восстановлены магнитами-уничтожителями, контрольное наблюдение подтверждает таблицу; срок её действия продлён.</translation>
        </message>
        <message>
            <source>B and C were restored with the corrector magnets, but no check observation confirms it: the validity is NOT extended. Confirm with a check observation on another heading.</source>
            <translation>B и C восстановлены магнитами-уничтожителями, но контрольного наблюдения нет: срок действия НЕ продлён. Подтвердите контрольным наблюдением на другом курсе.</translation>
        </message>
        <message>
            <source>⚠ The compass needs adjusting: the card in force was off by up to {off} (tolerance {tol}). The correctors were not moved; this table has B and C as found. The validity is NOT extended.</source>
            <translation>⚠ Требуется уничтожение девиации: расхождение с действующей таблицей до {off} (допуск {tol}). Уничтожители не перемещались; в этой таблице B и C такие, как найдены. Срок действия НЕ продлён.</translation>
        </message>
        <message>
            <source>⚠ The check observation does not confirm the card: swing the ship. The validity is NOT extended.</source>
            <translation>⚠ Контрольное наблюдение не подтверждает таблицу: определите девиацию на восьми курсах. Срок действия НЕ продлён.</translation>
        </message>
        <message>
            <source>On compass heading {heading}: deviation {deviation}; deflector reading {force:.1f} aboard, {shore:.1f} ashore.</source>
            <translation>На компасном курсе {heading}: девиация {deviation}; отсчёт дефлектора {force:.1f} на судне, {shore:.1f} на берегу.</translation>
        </message>
        <message>
            <source>B and C as found: B {b}, C {c}; change needed to restore the card: ΔB {db}, ΔC {dc}.</source>
            <translation>Найденные B и C: B {b}, C {c}; изменение для восстановления таблицы: ΔB {db}, ΔC {dc}.</translation>
        </message>
    </context>
    <context>
        <name>Celestial</name>
        <message>
            <source>{seconds:g} s of clock error cost {cost} here (the azimuth moves {rate} a minute); for {limit:g}° the time must be right to {duration}</source>
            <translation>ошибка часов в {seconds:g} с даёт здесь {cost} (азимут меняется на {rate} в минуту); для {limit:g}° время нужно знать с точностью до {duration}</translation>
        </message>
        <message>
            <source>{seconds:g} s of clock error cost {cost} here (the azimuth moves {rate} a minute)</source>
            <translation>ошибка часов в {seconds:g} с даёт здесь {cost} (азимут меняется на {rate} в минуту)</translation>
        </message>
        <message>
            <source>less than {least:.3f}°</source>
            <translation>менее {least:.3f}°</translation>
        </message>
        <message>
            <source>{hours:.0f} h</source>
            <translation>{hours:.0f} ч</translation>
        </message>
        <message>
            <source>{minutes:.0f} min</source>
            <translation>{minutes:.0f} мин</translation>
        </message>
        <message>
            <source>{seconds:.0f} s</source>
            <translation>{seconds:.0f} с</translation>
        </message>
        <message>
            <source>{seconds:.1f} s</source>
            <translation>{seconds:.1f} с</translation>
        </message>
        <message>
            <source>the sun is {altitude:.1f}° high (above {limit:g}°): its azimuth changes fast ({rate:.2f}° a minute) and a bearing this high is hard to take (a tilt of the azimuth circle errs by about its tilt × tan of the altitude); take it lower if you can</source>
            <translation>высота Солнца {altitude:.1f}° (больше {limit:g}°): его азимут меняется быстро ({rate:.2f}° в минуту), а пеленг на такой высоте взять трудно (наклон пеленгатора даёт ошибку около наклона × tg высоты); по возможности берите пеленг ниже</translation>
        </message>
        <message>
            <source>{body} is {altitude:.1f}° high (above {limit:g}°): its azimuth changes fast ({rate:.2f}° a minute) and a bearing this high is hard to take (a tilt of the azimuth circle errs by about its tilt × tan of the altitude); take it lower if you can</source>
            <translation>высота {body} {altitude:.1f}° (больше {limit:g}°): азимут меняется быстро ({rate:.2f}° в минуту), а пеленг на такой высоте взять трудно (наклон пеленгатора даёт ошибку около наклона × tg высоты); по возможности берите пеленг ниже</translation>
        </message>
        <message>
            <source>the azimuth changes fast: {seconds:g} s of clock error cost {cost:.2f}° here; take the time to the second</source>
            <translation>азимут меняется быстро: ошибка часов в {seconds:g} с даёт здесь {cost:.2f}°; замечайте время с точностью до секунды</translation>
        </message>
        <message>
            <source>the sun neither rises nor sets here today: no amplitude</source>
            <translation>сегодня Солнце здесь не восходит и не заходит: амплитуды нет</translation>
        </message>
        <message>
            <source>the amplitude gives {amplitude:05.1f}°, {offset:+.1f}° from the time azimuth: sin A = sin δ / cos φ holds only with the sun's centre on the celestial horizon; with its centre on the visible horizon it errs about 0.4° at 30° latitude, 1° at 50°, up to 2° at 60°. Use the time azimuth</source>
            <translation>по амплитуде {amplitude:05.1f}°, на {offset:+.1f}° от азимута по времени: sin A = sin δ / cos φ верна только при центре Солнца на истинном горизонте; при центре на видимом горизонте ошибка около 0,4° на широте 30°, 1° на 50°, до 2° на 60°. Пользуйтесь азимутом по времени</translation>
        </message>
        <message>
            <source>the sun is up ({altitude:.0f}° high): {body} can hardly be seen now; check the time (UTC) and the body</source>
            <translation>Солнце над горизонтом (высота {altitude:.0f}°): {body} сейчас едва ли видна; проверьте время (UTC) и светило</translation>
        </message>
    </context>
    <context>
        <name>CompassDialog</name>
        <message>
            <source>Compass</source>
            <translation>Компас</translation>
        </message>
        <message>
            <source>Standard</source>
            <translation>Главный</translation>
        </message>
        <message>
            <source>Steering</source>
            <translation>Путевой</translation>
        </message>
        <message>
            <source>Spare</source>
            <translation>Запасной</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>&amp;Назначение:</translation>
        </message>
        <message>
            <source>&amp;Maker:</source>
            <translation>&amp;Изготовитель:</translation>
        </message>
        <message>
            <source>M&amp;odel:</source>
            <translation>М&amp;одель:</translation>
        </message>
        <message>
            <source>&amp;Serial number:</source>
            <translation>&amp;Заводской номер:</translation>
        </message>
    </context>
    <context>
        <name>ConditionsBox</name>
        <message>
            <source>Conditions printed on the card</source>
            <translation>Условия, печатаемые в таблице</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>&amp;Место:</translation>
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
            <translation>или &amp;наклонение (°):</translation>
        </message>
        <message>
            <source>&amp;Circuits:</source>
            <translation>&amp;Цепи:</translation>
        </message>
        <message>
            <source>Re&amp;marks:</source>
            <translation>&amp;Замечания:</translation>
        </message>
        <message>
            <source>where the swing was made, e.g. 54°22'N 018°40'E, Gdańsk Bay</source>
            <translation>где определялась девиация, напр. 54°22'N 018°40'E, Гданьский залив</translation>
        </message>
        <message>
            <source>e.g. 18.5</source>
            <translation>напр. 18,5</translation>
        </message>
        <message>
            <source>e.g. 47.2</source>
            <translation>напр. 47,2</translation>
        </message>
        <message>
            <source>e.g. 68.5</source>
            <translation>напр. 68,5</translation>
        </message>
        <message>
            <source>degaussing and electrical circuits, e.g. degaussing off</source>
            <translation>размагничивающее устройство и электрические цепи, напр. РУ выключено</translation>
        </message>
        <message>
            <source>changeable errors: movable gear, cargo, heel</source>
            <translation>переменные погрешности: подвижное оборудование, груз, крен</translation>
        </message>
        <message>
            <source>horizontal intensity of the earth's field there, microtesla</source>
            <translation>горизонтальная составляющая поля Земли в этом месте, микротесла</translation>
        </message>
        <message>
            <source>vertical intensity there, microtesla, positive downwards</source>
            <translation>вертикальная составляющая там же, микротесла, положительна вниз</translation>
        </message>
        <message>
            <source>magnetic dip there, degrees, positive downwards (instead of Z)</source>
            <translation>магнитное наклонение там же, градусы, положительно вниз (вместо Z)</translation>
        </message>
    </context>
    <context>
        <name>ConfirmDelete</name>
        <message>
            <source>Delete</source>
            <translation>Удалить</translation>
        </message>
        <message>
            <source>Delete {what} and everything recorded on it?</source>
            <translation>Удалить {what} и всё, что по нему записано?</translation>
        </message>
        <message>
            <source>It has {records}. They will be deleted from the compass log for good; export them first to keep a copy.</source>
            <translation>Записи: {records}. Они будут безвозвратно удалены из журнала компаса; чтобы сохранить копию, сначала экспортируйте их.</translation>
        </message>
        <message>
            <source>Delete {what}?</source>
            <translation>Удалить {what}?</translation>
        </message>
    </context>
    <context>
        <name>ConverterWidget</name>
        <message>
            <source>The ship's position ({example}): the model's variation there is offered</source>
            <translation>Место судна ({example}): предлагается склонение модели в этой точке</translation>
        </message>
        <message>
            <source>Variation (declination) from the chart: 3.5E, -2, 2°30'W</source>
            <translation>Склонение с карты: 3,5E; -2; 2°30'W</translation>
        </message>
        <message>
            <source>Type a heading here (045, 45.5 or 045°30'); the other two follow</source>
            <translation>Введите здесь курс (045; 45,5 или 045°30'); два других пересчитаются</translation>
        </message>
        <message>
            <source>Compass heading</source>
            <translation>Компасный курс</translation>
        </message>
        <message>
            <source>Magnetic heading</source>
            <translation>Магнитный курс</translation>
        </message>
        <message>
            <source>True heading</source>
            <translation>Истинный курс</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>&amp;Место:</translation>
        </message>
        <message>
            <source>&amp;Variation:</source>
            <translation>&amp;Склонение:</translation>
        </message>
        <message>
            <source>&amp;Compass:</source>
            <translation>&amp;Компасный:</translation>
        </message>
        <message>
            <source>&amp;Magnetic:</source>
            <translation>М&amp;агнитный:</translation>
        </message>
        <message>
            <source>&amp;True:</source>
            <translation>&amp;Истинный:</translation>
        </message>
        <message>
            <source>Deviation:</source>
            <translation>Девиация:</translation>
        </message>
        <message>
            <source>No card in view.</source>
            <translation>Таблица девиации не выбрана.</translation>
        </message>
        <message>
            <source>With card {number} of {date}</source>
            <translation>По таблице № {number} от {date}</translation>
        </message>
        <message>
            <source>{model}: {value} ± {sigma:.1f}° (Ctrl+M)</source>
            <translation>{model}: {value} ± {sigma:.1f}° (Ctrl+M)</translation>
        </message>
        <message>
            <source>The World Magnetic Model's variation at this position today; Ctrl+M puts it into the variation field. The chart's value, typed, overrides it.</source>
            <translation>Склонение по Мировой магнитной модели в этой точке на сегодня; Ctrl+M вставляет его в поле склонения. Введённое значение с карты имеет приоритет.</translation>
        </message>
        <message>
            <source>Nothing is converted: select a card, or a compass that has one, in the navigator.</source>
            <translation>Пересчёта нет: выберите в навигаторе таблицу девиации или компас, у которого она есть.</translation>
        </message>
        <message>
            <source>Variation</source>
            <translation>Склонение</translation>
        </message>
        <message>
            <source>3.5E, 2°30'W</source>
            <translation>3,5E; 2°30'W</translation>
        </message>
        <message>
            <source>53 25.8 N 14 33 E</source>
            <translation>53 25,8 N 14 33 E</translation>
        </message>
    </context>
    <context>
        <name>Correctors</name>
        <message>
            <source>reduce B by {amount:.1f}°: strengthen the fore-and-aft magnets laid red end forward (raise them or add one), or weaken those laid red end aft; on a corrector with a scale in degrees, lower its reading by {amount:.1f}°</source>
            <translation>уменьшите B на {amount:.1f}°: усильте продольные магниты, положенные красным концом в нос (поднимите их или добавьте магнит), или ослабьте положенные красным концом в корму; на уничтожителе со шкалой в градусах уменьшите отсчёт на {amount:.1f}°</translation>
        </message>
        <message>
            <source>increase B by {amount:.1f}°: strengthen the fore-and-aft magnets laid red end aft (raise them or add one), or weaken those laid red end forward; on a corrector with a scale in degrees, raise its reading by {amount:.1f}°</source>
            <translation>увеличьте B на {amount:.1f}°: усильте продольные магниты, положенные красным концом в корму (поднимите их или добавьте магнит), или ослабьте положенные красным концом в нос; на уничтожителе со шкалой в градусах увеличьте отсчёт на {amount:.1f}°</translation>
        </message>
        <message>
            <source>reduce C by {amount:.1f}°: strengthen the athwartship magnets laid red end starboard (raise them or add one), or weaken those laid red end port; on a corrector with a scale in degrees, lower its reading by {amount:.1f}°</source>
            <translation>уменьшите C на {amount:.1f}°: усильте поперечные магниты, положенные красным концом на правый борт (поднимите их или добавьте магнит), или ослабьте положенные красным концом на левый борт; на уничтожителе со шкалой в градусах уменьшите отсчёт на {amount:.1f}°</translation>
        </message>
        <message>
            <source>increase C by {amount:.1f}°: strengthen the athwartship magnets laid red end port (raise them or add one), or weaken those laid red end starboard; on a corrector with a scale in degrees, raise its reading by {amount:.1f}°</source>
            <translation>увеличьте C на {amount:.1f}°: усильте поперечные магниты, положенные красным концом на левый борт (поднимите их или добавьте магнит), или ослабьте положенные красным концом на правый борт; на уничтожителе со шкалой в градусах увеличьте отсчёт на {amount:.1f}°</translation>
        </message>
        <message>
            <source>reduce D by {amount:.1f}°: move the spheres closer to the compass</source>
            <translation>уменьшите D на {amount:.1f}°: придвиньте шары ближе к компасу</translation>
        </message>
        <message>
            <source>increase D by {amount:.1f}°: move the spheres away from the compass</source>
            <translation>увеличьте D на {amount:.1f}°: отодвиньте шары от компаса</translation>
        </message>
    </context>
    <context>
        <name>Demo</name>
        <message>
            <source>Demonstration vessel</source>
            <translation>Демонстрационное судно</translation>
        </message>
        <message>
            <source>Demo roads, swinging ground</source>
            <translation>Демонстрационный рейд, девиационный полигон</translation>
        </message>
        <message>
            <source>A. Adjuster (demo)</source>
            <translation>А. Девиатор (демо)</translation>
        </message>
        <message>
            <source>ashore, 50 m from any iron</source>
            <translation>на берегу, в 50 м от железа</translation>
        </message>
        <message>
            <source>10 cm</source>
            <translation>10 см</translation>
        </message>
        <message>
            <source>tray 3 (28 cm below the card)</source>
            <translation>гнездо 3 (28 см ниже картушки)</translation>
        </message>
        <message>
            <source>tray 2 (33 cm below the card)</source>
            <translation>гнездо 2 (33 см ниже картушки)</translation>
        </message>
        <message>
            <source>2 × 12 cm, 31 cm from the card centre</source>
            <translation>2 × 12 см, 31 см от центра картушки</translation>
        </message>
        <message>
            <source>15 cm, forward of the binnacle</source>
            <translation>15 см, впереди нактоуза</translation>
        </message>
        <message>
            <source>1, red end up, 26 cm below the card</source>
            <translation>1, красным концом вверх, 26 см ниже картушки</translation>
        </message>
        <message>
            <source>Demo roads</source>
            <translation>Демонстрационный рейд</translation>
        </message>
        <message>
            <source>Demonstration data made by the ship simulator.</source>
            <translation>Демонстрационные данные, созданные имитатором судна.</translation>
        </message>
        <message>
            <source>{position} (demonstration)</source>
            <translation>{position} (демонстрационные данные)</translation>
        </message>
        <message>
            <source>no degaussing; circuits near the binnacle on, as at sea</source>
            <translation>размагничивающего устройства нет; цепи у нактоуза включены, как в море</translation>
        </message>
        <message>
            <source>Upright, holds empty, derricks stowed: cargo and heel may change the deviation.</source>
            <translation>Судно на ровном киле, трюмы пусты, стрелы по-походному: груз и крен могут изменить девиацию.</translation>
        </message>
        <message>
            <source>Leading line, port approach (demo)</source>
            <translation>Створ на подходе к порту (демо)</translation>
        </message>
        <message>
            <source>Second officer (demo)</source>
            <translation>Второй помощник (демо)</translation>
        </message>
        <message>
            <source>Leading line, port approach</source>
            <translation>Створ на подходе к порту</translation>
        </message>
        <message>
            <source>{record} Demonstration data.</source>
            <translation>{record} Демонстрационные данные.</translation>
        </message>
    </context>
    <context>
        <name>DeviationTableWidget</name>
        <message>
            <source>Deviation
(°, east +)</source>
            <translation>Девиация
(°, E +)</translation>
        </message>
    </context>
    <context>
        <name>Entries</name>
        <message>
            <source>deviation typed directly</source>
            <translation>введена вручную</translation>
        </message>
        <message>
            <source>leading line (transit)</source>
            <translation>створ</translation>
        </message>
        <message>
            <source>distant object</source>
            <translation>удалённый ориентир</translation>
        </message>
        <message>
            <source>gyrocompass</source>
            <translation>гирокомпас</translation>
        </message>
        <message>
            <source>GNSS true heading</source>
            <translation>истинный курс по GNSS</translation>
        </message>
        <message>
            <source>celestial bearing (sun, star)</source>
            <translation>пеленг светила (Солнце, звезда)</translation>
        </message>
        <message>
            <source>compass heading</source>
            <translation>компасный курс</translation>
        </message>
        <message>
            <source>deviation</source>
            <translation>девиация</translation>
        </message>
        <message>
            <source>true bearing (chart)</source>
            <translation>истинный пеленг (по карте)</translation>
        </message>
        <message>
            <source>variation</source>
            <translation>склонение</translation>
        </message>
        <message>
            <source>compass bearing</source>
            <translation>компасный пеленг</translation>
        </message>
        <message>
            <source>gyro heading</source>
            <translation>гирокомпасный курс</translation>
        </message>
        <message>
            <source>gyro error</source>
            <translation>поправка гирокомпаса</translation>
        </message>
        <message>
            <source>true heading</source>
            <translation>истинный курс</translation>
        </message>
        <message>
            <source>deflector readings</source>
            <translation>отсчёты дефлектора</translation>
        </message>
        <message>
            <source>body</source>
            <translation>светило</translation>
        </message>
        <message>
            <source>time (UTC)</source>
            <translation>время (UTC)</translation>
        </message>
        <message>
            <source>position</source>
            <translation>место</translation>
        </message>
        <message>
            <source>check this reading: {deviation:+.1f}° is {miss:.1f}° away from the {predicted:+.1f}° expected here</source>
            <translation>проверьте отсчёт: {deviation:+.1f}° отличается на {miss:.1f}° от ожидаемых здесь {predicted:+.1f}°</translation>
        </message>
        <message>
            <source>the readings scatter by {spread:.2f} ({percent:.1f} %); read again</source>
            <translation>разброс отсчётов {spread:.2f} ({percent:.1f} %); снимите заново</translation>
        </message>
        <message>
            <source>amplitude {amplitude}</source>
            <translation>амплитуда {amplitude}</translation>
        </message>
    </context>
    <context>
        <name>EntryEditor</name>
        <message>
            <source>063 or 063.5</source>
            <translation>063 или 063,5</translation>
        </message>
        <message>
            <source>1.5E, -2, 1°30'W</source>
            <translation>1,5E; -2; 1°30'W</translation>
        </message>
        <message>
            <source>3.5E or -2</source>
            <translation>3,5E или -2</translation>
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
            <translation>сейчас (F5)</translation>
        </message>
        <message>
            <source>no fresh heading from the feed</source>
            <translation>нет свежего курса от датчика</translation>
        </message>
        <message>
            <source>gyro reads low → add</source>
            <translation>ГК занижает → прибавить</translation>
        </message>
        <message>
            <source>sun, Polaris or a star (celestial bearing)</source>
            <translation>Солнце, Полярная или звезда (пеленг светила)</translation>
        </message>
        <message>
            <source>Compass &amp;heading:</source>
            <translation>&amp;Компасный курс:</translation>
        </message>
        <message>
            <source>&amp;Deviation:</source>
            <translation>&amp;Девиация:</translation>
        </message>
        <message>
            <source>True &amp;bearing (chart):</source>
            <translation>Истинный &amp;пеленг (карта):</translation>
        </message>
        <message>
            <source>&amp;Variation:</source>
            <translation>&amp;Склонение:</translation>
        </message>
        <message>
            <source>Compass bea&amp;ring:</source>
            <translation>Компасный п&amp;еленг:</translation>
        </message>
        <message>
            <source>&amp;Gyro heading:</source>
            <translation>&amp;Гирокомпасный курс:</translation>
        </message>
        <message>
            <source>Gyro &amp;error:</source>
            <translation>Поправка ги&amp;рокомпаса:</translation>
        </message>
        <message>
            <source>&amp;True heading:</source>
            <translation>Ис&amp;тинный курс:</translation>
        </message>
        <message>
            <source>Deflector &amp;readings:</source>
            <translation>&amp;Отсчёты дефлектора:</translation>
        </message>
        <message>
            <source>&amp;Position:</source>
            <translation>&amp;Место:</translation>
        </message>
        <message>
            <source>Time (&amp;UTC):</source>
            <translation>Время (&amp;UTC):</translation>
        </message>
        <message>
            <source>Deviation &amp;from:</source>
            <translation>&amp;Источник девиации:</translation>
        </message>
        <message>
            <source>Deviation (if known) &amp;from:</source>
            <translation>&amp;Источник девиации (если есть):</translation>
        </message>
        <message>
            <source>Bod&amp;y:</source>
            <translation>Свети&amp;ло:</translation>
        </message>
        <message>
            <source>gyro error: 0.4 low (or 0.4L, 0.4E, +0.4) is added to the gyro heading; 0.4 high (0.4H, 0.4W, -0.4) is subtracted</source>
            <translation>поправка гирокомпаса: 0,4 low (или 0,4L, 0,4E, +0,4) прибавляется к гирокомпасному курсу; 0,4 high (0,4H, 0,4W, -0,4) вычитается</translation>
        </message>
        <message>
            <source>Use the model (Ctrl+M)</source>
            <translation>Взять из модели (Ctrl+M)</translation>
        </message>
        <message>
            <source>{field} — several may be given, separated by spaces (optional)</source>
            <translation>{field} — можно несколько, через пробел (необязательно)</translation>
        </message>
        <message>
            <source>{field} — several may be given, separated by spaces</source>
            <translation>{field} — можно несколько, через пробел</translation>
        </message>
        <message>
            <source>time of the observation, UTC (14:05, 14:05:30, 2026-12-14 14:05Z); a local time needs its zone (15:05+01:00). Empty: the time it is recorded. F5: the time now</source>
            <translation>время наблюдения, UTC (14:05, 14:05:30, 2026-12-14 14:05Z); местному времени нужен пояс (15:05+01:00). Пусто: время записи. F5: текущее время</translation>
        </message>
        <message>
            <source>where the ship is, as on the chart: 53°25.8'N 014°33.0'E or 53 25.8 N 14 33 E (optional; a celestial bearing needs it). F5: the feed's position</source>
            <translation>место судна, как на карте: 53°25,8'N 014°33,0'E или 53 25,8 N 14 33 E (необязательно; нужно для пеленга светила). F5: место от датчика</translation>
        </message>
        <message>
            <source>the body whose compass bearing was taken; type to find a star</source>
            <translation>светило, на которое взят компасный пеленг; начните вводить, чтобы найти звезду</translation>
        </message>
        <message>
            <source>{sentence} {heading} — F5 takes it</source>
            <translation>{sentence} {heading} — F5 вставит</translation>
        </message>
        <message>
            <source>{example} (F5: the feed's)</source>
            <translation>{example} (F5: от датчика)</translation>
        </message>
        <message>
            <source>In the field: {advice}.</source>
            <translation>В поле: {advice}.</translation>
        </message>
        <message>
            <source>The model: {advice}.</source>
            <translation>Модель: {advice}.</translation>
        </message>
        <message>
            <source>The model: {advice}. Ctrl+M puts it in.</source>
            <translation>Модель: {advice}. Ctrl+M вставит.</translation>
        </message>
        <message>
            <source>{value} (model) — Ctrl+M</source>
            <translation>{value} (модель) — Ctrl+M</translation>
        </message>
        <message>
            <source>Deflector: mean of {n} readings {mean:.2f}, spread {spread:.2f}</source>
            <translation>Дефлектор: среднее из {n} отсчётов {mean:.2f}, разброс {spread:.2f}</translation>
        </message>
        <message>
            <source>for now, {when} (type the time of the bearing if it was earlier); {notes}</source>
            <translation>на текущий момент, {when} (введите время пеленга, если он взят раньше); {notes}</translation>
        </message>
    </context>
    <context>
        <name>EntryListPage</name>
        <message>
            <source>&amp;Add this heading</source>
            <translation>&amp;Добавить этот курс</translation>
        </message>
        <message>
            <source>&amp;Withdraw the selected reading</source>
            <translation>&amp;Исключить выбранный отсчёт</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Не записано: {reason}</translation>
        </message>
        <message>
            <source>Not withdrawn: {reason}</source>
            <translation>Не исключено: {reason}</translation>
        </message>
    </context>
    <context>
        <name>FeedDialog</name>
        <message>
            <source>{age:.1f} s ago</source>
            <translation>{age:.1f} с назад</translation>
        </message>
        <message>
            <source>{minutes:.0f} min ago</source>
            <translation>{minutes:.0f} мин назад</translation>
        </message>
        <message>
            <source>Heading feed</source>
            <translation>Приём курса</translation>
        </message>
        <message>
            <source>Off</source>
            <translation>Выключен</translation>
        </message>
        <message>
            <source>UDP (the bridge network)</source>
            <translation>UDP (сеть мостика)</translation>
        </message>
        <message>
            <source>Serial port</source>
            <translation>Последовательный порт</translation>
        </message>
        <message>
            <source>0.0.0.0 listens on every network; 239.192.0.x joins an IEC 61162-450 group</source>
            <translation>0.0.0.0 — приём из всех сетей; 239.192.0.x — подключение к группе IEC 61162-450</translation>
        </message>
        <message>
            <source>&amp;Source:</source>
            <translation>&amp;Источник:</translation>
        </message>
        <message>
            <source>UDP &amp;port:</source>
            <translation>&amp;Порт UDP:</translation>
        </message>
        <message>
            <source>Listen on &amp;address:</source>
            <translation>&amp;Адрес приёма:</translation>
        </message>
        <message>
            <source>Serial p&amp;ort:</source>
            <translation>Последовательный по&amp;рт:</translation>
        </message>
        <message>
            <source>&amp;Baud rate:</source>
            <translation>&amp;Скорость, бод:</translation>
        </message>
        <message>
            <source>Coming in now</source>
            <translation>Поступает сейчас</translation>
        </message>
        <message>
            <source>True heading (gyro, satellite compass):</source>
            <translation>Истинный курс (гирокомпас, спутниковый компас):</translation>
        </message>
        <message>
            <source>Magnetic heading (transmitting compass):</source>
            <translation>Магнитный курс (компас с дист. передачей):</translation>
        </message>
        <message>
            <source>Position:</source>
            <translation>Место:</translation>
        </message>
        <message>
            <source>UTC:</source>
            <translation>UTC:</translation>
        </message>
        <message>
            <source>Status:</source>
            <translation>Состояние:</translation>
        </message>
        <message>
            <source>Send the corrected heading (for an ECDIS or autopilot)</source>
            <translation>Передача исправленного курса (для ЭКНИС или авторулевого)</translation>
        </message>
        <message>
            <source>Send a true heading (HDT, talker HC) computed from the magnetic compass's HDG through the card shown — for when the gyro fails</source>
            <translation>Передавать истинный курс (HDT, источник HC), рассчитанный по HDG магнитного компаса с показанной таблицей девиации, — на случай отказа гирокомпаса</translation>
        </message>
        <message>
            <source>To a&amp;ddress:</source>
            <translation>Адрес по&amp;лучателя:</translation>
        </message>
        <message>
            <source>UDP port to se&amp;nd to:</source>
            <translation>Порт UDP о&amp;тправки:</translation>
        </message>
        <message>
            <source>Sending:</source>
            <translation>Передача:</translation>
        </message>
        <message>
            <source> — too old to use</source>
            <translation> — устарело, не используется</translation>
        </message>
        <message>
            <source>; deviation {value}</source>
            <translation>; девиация {value}</translation>
        </message>
        <message>
            <source>; variation {value}</source>
            <translation>; склонение {value}</translation>
        </message>
        <message>
            <source>Give the serial port, like /dev/ttyUSB0 or COM3.</source>
            <translation>Укажите последовательный порт, например /dev/ttyUSB0 или COM3.</translation>
        </message>
        <message>
            <source>{address!r} is not an IP address; 0.0.0.0 listens on every network.</source>
            <translation>{address!r} — не IP-адрес; 0.0.0.0 — приём из всех сетей.</translation>
        </message>
        <message>
            <source>{address!r} is not an IP address to send the heading to.</source>
            <translation>{address!r} — не IP-адрес для передачи курса.</translation>
        </message>
        <message>
            <source>Not kept in the log: {why}</source>
            <translation>Не сохранено в журнале компаса: {why}</translation>
        </message>
        <message>
            <source>card {number} of {date}</source>
            <translation>таблица № {number} от {date}</translation>
        </message>
    </context>
    <context>
        <name>Figures</name>
        <message>
            <source>Compass heading (°)</source>
            <translation>Компасный курс (°)</translation>
        </message>
        <message>
            <source>m_B (eq. 16)</source>
            <translation>m_B (ф. 16)</translation>
        </message>
        <message>
            <source>m_C (eq. 16)</source>
            <translation>m_C (ф. 16)</translation>
        </message>
        <message>
            <source>m_B, Monte Carlo</source>
            <translation>m_B, Монте-Карло</translation>
        </message>
        <message>
            <source>m_C, Monte Carlo</source>
            <translation>m_C, Монте-Карло</translation>
        </message>
        <message>
            <source>best {heading}</source>
            <translation>лучший {heading}</translation>
        </message>
        <message>
            <source>worst {heading}</source>
            <translation>худший {heading}</translation>
        </message>
        <message>
            <source>Error of B and C (°)</source>
            <translation>Ошибка B и C (°)</translation>
        </message>
        <message>
            <source>Accuracy of a single-heading update of B and C</source>
            <translation>Точность уточнения B и C по одному курсу</translation>
        </message>
        <message>
            <source>M_δ = √(m_B² + m_C²) = {M:.2f}° (eq. 18).</source>
            <translation>M_δ = √(m_B² + m_C²) = {M:.2f}° (ф. 18).</translation>
        </message>
        <message>
            <source>Best compass heading for an update with these instruments: {best}; worst: {worst}.</source>
            <translation>Лучший компасный курс для уточнения с этими приборами: {best}; худший: {worst}.</translation>
        </message>
        <message>
            <source>On north and south B rests on the deflector (H_k, H, λ), C on the deviation; on east and west the other way round.</source>
            <translation>На N и S точность B зависит от дефлектора (H_k, H, λ), C — от девиации; на E и W наоборот.</translation>
        </message>
        <message>
            <source>The Monte Carlo check (eq. 8 solved for every trial) agrees with eq. (16) within {gap:.3f}°.</source>
            <translation>Проверка методом Монте-Карло (ф. 8 решена для каждого испытания) совпадает с ф. (16) в пределах {gap:.3f}°.</translation>
        </message>
        <message>
            <source>residual</source>
            <translation>невязка</translation>
        </message>
        <message>
            <source>suspect</source>
            <translation>сомнительное</translation>
        </message>
        <message>
            <source>Observed − fitted (°)</source>
            <translation>Наблюд. − расчётн. (°)</translation>
        </message>
        <message>
            <source>Residuals of the swing</source>
            <translation>Невязки определения девиации</translation>
        </message>
        <message numerus="yes">
            <source>σ = {sigma:.2f}° (%n degrees of freedom)</source>
            <translation>
                <numerusform>σ = {sigma:.2f}° (%n степень свободы)</numerusform>
                <numerusform>σ = {sigma:.2f}° (%n степени свободы)</numerusform>
                <numerusform>σ = {sigma:.2f}° (%n степеней свободы)</numerusform>
            </translation>
        </message>
        <message>
            <source>no redundancy</source>
            <translation>нет избыточных наблюдений</translation>
        </message>
    </context>
    <context>
        <name>FinishPage</name>
        <message>
            <source>anything worth keeping (weather, draught, cargo)</source>
            <translation>всё, что стоит сохранить (погода, осадка, груз)</translation>
        </message>
        <message>
            <source>&amp;Notes:</source>
            <translation>&amp;Примечания:</translation>
        </message>
        <message>
            <source>Valid until &lt;b&gt;{date}&lt;/b&gt;.</source>
            <translation>Действительна до &lt;b&gt;{date}&lt;/b&gt;.</translation>
        </message>
    </context>
    <context>
        <name>Flow</name>
        <message>
            <source>{variation:.1f}°{side} from {model} ± {sigma:.1f}°; the chart's value overrides it</source>
            <translation>{variation:.1f}°{side} по {model} ± {sigma:.1f}°; значение с карты имеет приоритет</translation>
        </message>
        <message>
            <source>H here {h} nT ({model})</source>
            <translation>H здесь {h} nT ({model})</translation>
        </message>
        <message>
            <source>{field}: give the name (it goes on the card)</source>
            <translation>{field}: укажите фамилию (она вносится в таблицу)</translation>
        </message>
        <message>
            <source>the card is stored, but no backup could be made: {error}</source>
            <translation>таблица сохранена, но резервную копию создать не удалось: {error}</translation>
        </message>
        <message>
            <source>these readings put the ship on magnetic {magnetic:05.1f}°, not {step:03.0f}°</source>
            <translation>по этим отсчётам судно на МК {magnetic:05.1f}°, а не {step:03.0f}°</translation>
        </message>
        <message>
            <source>{field}: {where}; steady the ship on magnetic {step:03.0f}° ({name})</source>
            <translation>{field}: {where}; приведите судно на МК {step:03.0f}° ({name})</translation>
        </message>
        <message>
            <source>Before swinging: {item}</source>
            <translation>Перед определением девиации: {item}</translation>
        </message>
        <message>
            <source>Set the corrector as asked, record its position, then press “Corrector set — next step”</source>
            <translation>Установите уничтожитель, как указано, запишите его положение и нажмите «Уничтожитель установлен — следующий шаг»</translation>
        </message>
        <message>
            <source>Airy's sequence: observe on magnetic {heading:03.0f}° ({name}) next, or skip the rest</source>
            <translation>Способ Эри: далее наблюдение на МК {heading:03.0f}° ({name}) или пропустите остальные шаги</translation>
        </message>
        <message numerus="yes">
            <source>The residual swing needs deviations on %n more heading(s) (at least eight, any headings)</source>
            <translation>
                <numerusform>Для остаточной девиации нужны наблюдения ещё на %n курсе (не менее восьми, любые курсы)</numerusform>
                <numerusform>Для остаточной девиации нужны наблюдения ещё на %n курсах (не менее восьми, любые курсы)</numerusform>
                <numerusform>Для остаточной девиации нужны наблюдения ещё на %n курсах (не менее восьми, любые курсы)</numerusform>
            </translation>
        </message>
        <message>
            <source>Residual swing on {headings} headings, σ {sigma:.2f}°</source>
            <translation>Остаточная девиация определена на {headings} курсах, σ {sigma:.2f}°</translation>
        </message>
        <message>
            <source>Residual swing on {headings} headings</source>
            <translation>Остаточная девиация определена на {headings} курсах</translation>
        </message>
        <message numerus="yes">
            <source>; Airy's sequence in %n steps</source>
            <translation>
                <numerusform>; способ Эри: %n шаг</numerusform>
                <numerusform>; способ Эри: %n шага</numerusform>
                <numerusform>; способ Эри: %n шагов</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>; %n suspect reading(s)</source>
            <translation>
                <numerusform>; %n сомнительный отсчёт</numerusform>
                <numerusform>; %n сомнительных отсчёта</numerusform>
                <numerusform>; %n сомнительных отсчётов</numerusform>
            </translation>
        </message>
        <message>
            <source>; residual deviation up to {largest:+.1f}°, beyond the tolerance</source>
            <translation>; остаточная девиация до {largest:+.1f}°, сверх допуска</translation>
        </message>
        <message>
            <source>; λ {lam:.4f} carried over from the card of {issued} (no deflector readings)</source>
            <translation>; λ {lam:.4f} перенесён из таблицы от {issued} (нет отсчётов дефлектора)</translation>
        </message>
        <message>
            <source>; no λ (the deflector was not read): single-heading updates need it, determine it with the deflector</source>
            <translation>; λ нет (отсчёты дефлектора не снимались): он нужен для уточнения по одному курсу, определите его дефлектором</translation>
        </message>
        <message>
            <source>this compass has no card yet: λ is stored on the card, so start with a full compensation</source>
            <translation>у этого компаса ещё нет таблицы девиации: λ хранится в таблице, поэтому начните с полного уничтожения девиации</translation>
        </message>
        <message>
            <source>check this reading: {reading:.1f} is {percent:.0f} % from the {expected:.1f} the card expects</source>
            <translation>проверьте отсчёт: {reading:.1f} отличается на {percent:.0f} % от ожидаемого по таблице {expected:.1f}</translation>
        </message>
        <message>
            <source>Shore readings: read the deflector ashore, away from iron, and enter it</source>
            <translation>Отсчёты на берегу: снимите отсчёт дефлектора на берегу, вдали от железа, и введите его</translation>
        </message>
        <message numerus="yes">
            <source>Readings aboard on %n more heading(s) are needed (eight in all, spread round the compass)</source>
            <translation>
                <numerusform>Нужны отсчёты на судне ещё на %n курсе (всего восемь, по всему горизонту)</numerusform>
                <numerusform>Нужны отсчёты на судне ещё на %n курсах (всего восемь, по всему горизонту)</numerusform>
                <numerusform>Нужны отсчёты на судне ещё на %n курсах (всего восемь, по всему горизонту)</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n reading(s) without a deviation were left out: λ comes from the {observed} with their deviations</source>
            <translation>
                <numerusform>%n отсчёт без девиации не учтён: λ получен по {observed} отсчётам с девиацией</numerusform>
                <numerusform>%n отсчёта без девиации не учтены: λ получен по {observed} отсчётам с девиацией</numerusform>
                <numerusform>%n отсчётов без девиации не учтены: λ получен по {observed} отсчётам с девиацией</numerusform>
            </translation>
        </message>
        <message>
            <source>the deviations observed depart from the card by up to {miss:.1f}° near {heading:03.0f}°: the card may be out of date (λ does not depend on it; a single-heading update or a swing will show it)</source>
            <translation>наблюдённая девиация отличается от таблицы до {miss:.1f}° около {heading:03.0f}°: таблица может быть устаревшей (λ от неё не зависит; это покажет уточнение по одному курсу или определение девиации)</translation>
        </message>
        <message>
            <source>λ determined with the deflector on {headings} headings: {lam:.4f}{std} (by the simplified formula {simplified:.4f}); coefficients of card {number} of {issued}.</source>
            <translation>λ определён дефлектором на {headings} курсах: {lam:.4f}{std} (по упрощённой формуле {simplified:.4f}); коэффициенты таблицы {number} от {issued}.</translation>
        </message>
        <message>
            <source> λ is not known to 0.8 %: not good enough for single-heading updates.</source>
            <translation> λ определён с ошибкой более 0,8 %: недостаточно для уточнения по одному курсу.</translation>
        </message>
        <message>
            <source>this compass has no card yet: a single-heading update restores a card's B and C, so start with a full compensation</source>
            <translation>у этого компаса ещё нет таблицы девиации: уточнение по одному курсу восстанавливает B и C таблицы, поэтому начните с полного уничтожения девиации</translation>
        </message>
        <message>
            <source>the card has no λ: determine it with the deflector first (λ from the deflector)</source>
            <translation>в таблице нет λ: сначала определите его дефлектором (λ по дефлектору)</translation>
        </message>
        <message>
            <source>Say whether the correctors were moved</source>
            <translation>Укажите, перемещались ли уничтожители</translation>
        </message>
        <message>
            <source>{record} Updated on one heading from card {number} of {issued}</source>
            <translation>{record} Уточнена по одному курсу из таблицы {number} от {issued}</translation>
        </message>
        <message>
            <source>; validity extended.</source>
            <translation>; срок действия продлён.</translation>
        </message>
        <message>
            <source>; valid until {date} as the card it updates.</source>
            <translation>; действительна до {date}, как уточняемая таблица.</translation>
        </message>
    </context>
    <context>
        <name>FlowPage</name>
        <message>
            <source>the position typed</source>
            <translation>введённое место</translation>
        </message>
        <message>
            <source>the survey's position</source>
            <translation>место работ по девиации</translation>
        </message>
        <message>
            <source>the last observation's position</source>
            <translation>место последнего наблюдения</translation>
        </message>
        <message>
            <source>the feed's position</source>
            <translation>место от датчика</translation>
        </message>
        <message>
            <source>{h}, at {where}: a sanity check of the shore reading</source>
            <translation>{h}, {where}: для проверки отсчёта на берегу</translation>
        </message>
        <message>
            <source>⚠ Not saved: {reason}. What you typed stays here and is saved as soon as the log can be written.</source>
            <translation>⚠ Не сохранено: {reason}. Введённое остаётся здесь и будет сохранено, как только журнал станет доступен для записи.</translation>
        </message>
        <message>
            <source>&amp;Place:</source>
            <translation>&amp;Место:</translation>
        </message>
    </context>
    <context>
        <name>FlowWizard</name>
        <message>
            <source>Cannot resume</source>
            <translation>Продолжить нельзя</translation>
        </message>
        <message>
            <source>Unfinished survey</source>
            <translation>Незавершённые работы</translation>
        </message>
        <message numerus="yes">
            <source>An unfinished survey of {date} was found (%n observation(s) recorded).</source>
            <translation>
                <numerusform>Найдены незавершённые работы по девиации от {date} (записано %n наблюдение).</numerusform>
                <numerusform>Найдены незавершённые работы по девиации от {date} (записано %n наблюдения).</numerusform>
                <numerusform>Найдены незавершённые работы по девиации от {date} (записано %n наблюдений).</numerusform>
            </translation>
        </message>
        <message>
            <source>Resume it where you were, or start anew (the unfinished one is kept in the log, marked abandoned)?</source>
            <translation>Продолжить с того места, где остановились, или начать заново (незавершённые работы останутся в журнале с отметкой «прекращены»)?</translation>
        </message>
        <message>
            <source>&amp;Resume</source>
            <translation>&amp;Продолжить</translation>
        </message>
        <message>
            <source>Start &amp;anew</source>
            <translation>&amp;Начать заново</translation>
        </message>
        <message>
            <source>Cannot start</source>
            <translation>Начать нельзя</translation>
        </message>
        <message>
            <source>Close the wizard?</source>
            <translation>Закрыть мастер?</translation>
        </message>
        <message>
            <source>What you entered is kept: every field and every reading is already in the log, and the survey can be resumed where you are (open the same procedure again and choose Resume).</source>
            <translation>Введённое сохранено: каждое поле и каждый отсчёт уже в журнале, и работы можно продолжить с этого места (откройте ту же процедуру снова и выберите «Продолжить»).</translation>
        </message>
        <message>
            <source>&amp;Close the wizard</source>
            <translation>&amp;Закрыть мастер</translation>
        </message>
        <message>
            <source>&amp;Keep working</source>
            <translation>П&amp;родолжить работу</translation>
        </message>
    </context>
    <context>
        <name>FullWizard</name>
        <message>
            <source>fore-and-aft magnets (B)</source>
            <translation>продольные магниты (B)</translation>
        </message>
        <message>
            <source>athwartship magnets (C)</source>
            <translation>поперечные магниты (C)</translation>
        </message>
        <message>
            <source>spheres (D)</source>
            <translation>шары (D)</translation>
        </message>
        <message>
            <source>Residual swing</source>
            <translation>Остаточная девиация</translation>
        </message>
        <message>
            <source>The deviation on at least eight headings — any headings, more is better — with the deflector's readings if you have them.</source>
            <translation>Девиация не менее чем на восьми курсах — любых, чем больше, тем лучше — с отсчётами дефлектора, если они есть.</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Компасный курс (°)</translation>
        </message>
        <message>
            <source>Deviation (°)</source>
            <translation>Девиация (°)</translation>
        </message>
        <message>
            <source>From</source>
            <translation>Источник</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Отсчёты дефлектора</translation>
        </message>
        <message>
            <source>Note</source>
            <translation>Примечание</translation>
        </message>
        <message numerus="yes">
            <source>%n heading(s) (at least {needed})</source>
            <translation>
                <numerusform>%n курс (не менее {needed})</numerusform>
                <numerusform>%n курса (не менее {needed})</numerusform>
                <numerusform>%n курсов (не менее {needed})</numerusform>
            </translation>
        </message>
        <message>
            <source>Full compensation — {compass}</source>
            <translation>Полное уничтожение девиации — {compass}</translation>
        </message>
        <message>
            <source>The deflector ashore (optional)</source>
            <translation>Дефлектор на берегу (необязательно)</translation>
        </message>
        <message>
            <source>For λ: read the deflector ashore, away from iron; then read it aboard with each heading of the swing. Leave empty to skip.</source>
            <translation>Для λ: снимите отсчёт дефлектора на берегу, вдали от железа; затем на судне на каждом курсе. Оставьте пустым, чтобы пропустить.</translation>
        </message>
    </context>
    <context>
        <name>Geomag</name>
        <message>
            <source>{years:.1f} years</source>
            <translation>{years:.1f} года</translation>
        </message>
        <message numerus="yes">
            <source>%n day(s)</source>
            <translation>
                <numerusform>%n день</numerusform>
                <numerusform>%n дня</numerusform>
                <numerusform>%n дней</numerusform>
            </translation>
        </message>
        <message>
            <source>H is {h:.0f} nT, under {limit:.0f} nT: the blackout zone around the magnetic pole; the compass is unreliable here; the model's declination is not to be trusted</source>
            <translation>H = {h:.0f} nT, меньше {limit:.0f} nT: зона недостоверности (blackout) вокруг магнитного полюса; компас здесь ненадёжен, склонению по модели доверять нельзя</translation>
        </message>
        <message>
            <source>H is {h:.0f} nT, under {limit:.0f} nT: the caution zone around the magnetic pole; the compass is sluggish and the model's declination uncertain (± {sigma:.1f}°); check it against observations</source>
            <translation>H = {h:.0f} nT, меньше {limit:.0f} nT: зона осторожности (caution) вокруг магнитного полюса; компас вял, склонение по модели неточно (± {sigma:.1f}°); проверяйте его наблюдениями</translation>
        </message>
        <message>
            <source>{year:.2f} is {span} before {model} begins (it is valid {start:.1f}–{end:.1f}): its change with time is run backwards and the values may be off by degrees; take the variation from a chart or a model of that date</source>
            <translation>{year:.2f} — за {span} до начала {model} (модель действует {start:.1f}–{end:.1f}): её вековой ход продлён назад, значения могут ошибаться на градусы; возьмите склонение с карты или из модели на эту дату</translation>
        </message>
        <message>
            <source>{year:.2f} is {span} after {model} ends (it is valid {start:.1f}–{end:.1f}): its change with time is extrapolated and the error grows every year; use the model that replaces it</source>
            <translation>{year:.2f} — через {span} после окончания {model} (модель действует {start:.1f}–{end:.1f}): её вековой ход экстраполирован, и ошибка растёт с каждым годом; используйте сменившую её модель</translation>
        </message>
    </context>
    <context>
        <name>GraphicsScene</name>
        <message>
            <source>Export...</source>
            <translation>Экспорт...</translation>
        </message>
    </context>
    <context>
        <name>HeadingFeed</name>
        <message>
            <source>heading feed off</source>
            <translation>приём курса выключен</translation>
        </message>
        <message>
            <source>cannot listen: {address} port {port} is not an address and port</source>
            <translation>приём невозможен: {address}, порт {port} — неверные адрес и порт</translation>
        </message>
        <message>
            <source>cannot listen on UDP {port}: {why}</source>
            <translation>не удаётся вести приём на UDP {port}: {why}</translation>
        </message>
        <message>
            <source>cannot join the multicast group {group}: {why}</source>
            <translation>не удаётся подключиться к группе multicast {group}: {why}</translation>
        </message>
        <message>
            <source>serial {port} at {baud} baud</source>
            <translation>последовательный порт {port}, {baud} бод</translation>
        </message>
        <message>
            <source>{sentence} (computed, not used)</source>
            <translation>{sentence} (расчётный, не используется)</translation>
        </message>
        <message>
            <source>listening on {source}</source>
            <translation>приём: {source}</translation>
        </message>
        <message>
            <source>receiving {sentences} on {source}</source>
            <translation>принимаются {sentences} ({source})</translation>
        </message>
        <message>
            <source>{why} — {sentence} from {origin}</source>
            <translation>{why} — {sentence} от {origin}</translation>
        </message>
        <message>
            <source>no data for {seconds:.0f} s on {source}</source>
            <translation>нет данных {seconds:.0f} с ({source})</translation>
        </message>
        <message>
            <source>cannot open the serial port {port}: {why}</source>
            <translation>не удаётся открыть последовательный порт {port}: {why}</translation>
        </message>
        <message>
            <source>the serial port {port} failed: {why}</source>
            <translation>отказ последовательного порта {port}: {why}</translation>
        </message>
    </context>
    <context>
        <name>HeadingSender</name>
        <message>
            <source>cannot send: {address!r} is not an IP address</source>
            <translation>передача невозможна: {address!r} — не IP-адрес</translation>
        </message>
        <message>
            <source>sending HDT to {address}:{port}, from HDG through the card</source>
            <translation>передаётся HDT на {address}:{port}, по HDG с таблицей девиации</translation>
        </message>
        <message>
            <source>not sending</source>
            <translation>передача выключена</translation>
        </message>
        <message>
            <source>not sending: no card is shown in the window (select the compass's card)</source>
            <translation>не передаётся: в окне не показана таблица девиации (выберите таблицу компаса)</translation>
        </message>
        <message>
            <source>not sending: {reason}</source>
            <translation>не передаётся: {reason}</translation>
        </message>
        <message>
            <source>sent {sentence} (card: {card})</source>
            <translation>передано {sentence} (таблица: {card})</translation>
        </message>
        <message>
            <source>the card shown</source>
            <translation>показанная в окне</translation>
        </message>
    </context>
    <context>
        <name>HistoryView</name>
        <message>
            <source>Issued</source>
            <translation>Выпущена</translation>
        </message>
        <message>
            <source>Card</source>
            <translation>Таблица</translation>
        </message>
        <message>
            <source>Moved since the card before</source>
            <translation>Изменение с предыдущей таблицы</translation>
        </message>
        <message numerus="yes">
            <source>The compass error book on {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° from %n check(s) (the stars on the plot: its estimate at each check since the card).</source>
            <translation>
                <numerusform>Журнал поправок компаса на {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° по %n проверке (звёздочки на графике: его оценка при каждой проверке после выпуска таблицы).</numerusform>
                <numerusform>Журнал поправок компаса на {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° по %n проверкам (звёздочки на графике: его оценка при каждой проверке после выпуска таблицы).</numerusform>
                <numerusform>Журнал поправок компаса на {date}: B {b} ± {sb:.2f}°, C {c} ± {sc:.2f}° по %n проверкам (звёздочки на графике: его оценка при каждой проверке после выпуска таблицы).</numerusform>
            </translation>
        </message>
        <message>
            <source>No cards yet for this compass.</source>
            <translation>Для этого компаса ещё нет таблиц девиации.</translation>
        </message>
        <message>
            <source>full compensation</source>
            <translation>полное уничтожение девиации</translation>
        </message>
        <message>
            <source>single-heading update</source>
            <translation>уточнение по одному курсу</translation>
        </message>
        <message>
            <source>λ</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>импорт</translation>
        </message>
        <message numerus="yes">
            <source>%n card(s) since {first}.</source>
            <translation>
                <numerusform>%n таблица с {first}.</numerusform>
                <numerusform>%n таблицы с {first}.</numerusform>
                <numerusform>%n таблиц с {first}.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>The card in force is %n day(s) old (limit {limit}).</source>
            <translation>
                <numerusform>Действующей таблице %n день (предел {limit}).</numerusform>
                <numerusform>Действующей таблице %n дня (предел {limit}).</numerusform>
                <numerusform>Действующей таблице %n дней (предел {limit}).</numerusform>
            </translation>
        </message>
        <message>
            <source>⚠ The card is old: check B and C with a single-heading update, or swing the ship.</source>
            <translation>⚠ Таблица устарела: проверьте B и C уточнением по одному курсу или определите девиацию на восьми курсах.</translation>
        </message>
        <message>
            <source>{names} and {last}</source>
            <translation>{names} и {last}</translation>
        </message>
        <message>
            <source>⚠ On {date} {names} had moved beyond the tolerance.</source>
            <translation>⚠ На {date} вне допуска: {names}.</translation>
        </message>
    </context>
    <context>
        <name>InputError</name>
        <message>
            <source>expected a number, got {value!r}</source>
            <translation>ожидалось число, получено {value!r}</translation>
        </message>
        <message>
            <source>must be a number ≥ 0, got {value!r}</source>
            <translation>должно быть числом ≥ 0, получено {value!r}</translation>
        </message>
        <message>
            <source>the number of trials must be an integer ≥ 2, got {value!r}</source>
            <translation>число испытаний должно быть целым ≥ 2, получено {value!r}</translation>
        </message>
        <message>
            <source>045, 45, 045.5 or 045°30'</source>
            <translation>045; 45; 045,5 или 045°30'</translation>
        </message>
        <message>
            <source>3.5, -1.2, 3.5E, 1.2 W or 1°30'W</source>
            <translation>3,5; -1,2; 3,5E; 1,2 W или 1°30'W</translation>
        </message>
        <message>
            <source>0.4 low, 0.4L, 0.4 high, 0.4H, +0.4, -0.4, 0.4E or 0.4W</source>
            <translation>0,4 low; 0,4L; 0,4 high; 0,4H; +0,4; -0,4; 0,4E или 0,4W</translation>
        </message>
        <message>
            <source>is empty; write it like {example}</source>
            <translation>пусто; введите, например: {example}</translation>
        </message>
        <message>
            <source>cannot read {text!r}; write it like {example}</source>
            <translation>не удаётся прочитать {text!r}; введите, например: {example}</translation>
        </message>
        <message>
            <source>expected a number like {example}, got {value!r}</source>
            <translation>ожидалось число, например {example}; получено {value!r}</translation>
        </message>
        <message>
            <source>{value} is not a number; write it like {example}</source>
            <translation>{value} — не число; введите, например: {example}</translation>
        </message>
        <message>
            <source>{text!r} has both a sign and {letters}; give one of them, like {example}</source>
            <translation>в {text!r} указаны и знак, и {letters}; оставьте что-то одно, например: {example}</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±{limit:g}°; check the reading</source>
            <translation>{value:g}° выходит за ±{limit:g}°; проверьте отсчёт</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±{limit:g}°: a gyro this far off is not settled; check the reading (write it like {example})</source>
            <translation>{value:g}° выходит за ±{limit:g}°: гирокомпас с такой поправкой не пришёл в меридиан; проверьте отсчёт (вводите, например: {example})</translation>
        </message>
        <message>
            <source>{value:g}° is outside 0–360; write it like {example}</source>
            <translation>{value:g}° вне 0–360; введите, например: {example}</translation>
        </message>
        <message>
            <source>must be positive: no reading is without error</source>
            <translation>должно быть положительным: отсчётов без ошибок не бывает</translation>
        </message>
        <message>
            <source>λ = {value!r} is not a shielding coefficient (0 &lt; λ &lt; 2)</source>
            <translation>λ = {value!r} — не коэффициент экранирования (0 &lt; λ &lt; 2)</translation>
        </message>
        <message>
            <source>must be a positive number of degrees, got {value!r}</source>
            <translation>должно быть положительным числом градусов, получено {value!r}</translation>
        </message>
        <message>
            <source>a deviation of {deviation:+.1f}° on {heading} is more than the card's A, D, E allow any settled compass: check its sign</source>
            <translation>девиация {deviation:+.1f}° на КК {heading} больше, чем A, D, E таблицы допускают для устойчивого компаса: проверьте её знак</translation>
        </message>
        <message>
            <source>deflector readings are positive</source>
            <translation>отсчёты дефлектора положительны</translation>
        </message>
        <message>
            <source>no checks to use: every check is excluded or there are none</source>
            <translation>нет проверок для расчёта: все исключены или их нет</translation>
        </message>
        <message>
            <source>{count} check(s) on {headings} cannot separate B and C: a deviation check on another heading is needed</source>
            <translation>проверок на КК {headings}: {count} — этого мало, чтобы разделить B и C: нужна проверка девиации на другом курсе</translation>
        </message>
        <message>
            <source>{count} check(s) between {low} and {high} cannot separate B and C: a deviation check on another heading is needed</source>
            <translation>проверок на КК от {low} до {high}: {count} — этого мало, чтобы разделить B и C: нужна проверка девиации на другом курсе</translation>
        </message>
        <message>
            <source>these checks give B = {B:+.1f}°, C = {C:+.1f}°, more than any settled compass could have; check the deviations' signs (easterly positive), the headings and the deflector readings</source>
            <translation>эти проверки дают B = {B:+.1f}°, C = {C:+.1f}° — больше, чем возможно у устойчивого компаса; проверьте знаки девиаций (восточная положительна), курсы и отсчёты дефлектора</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: its stored table is incomplete</source>
            <translation>таблица девиации повреждена в журнале компаса: сохранённая таблица неполна</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: its stored table is incomplete</source>
            <translation>{what}: повреждена в журнале компаса: сохранённая таблица неполна</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: its coefficients describe no compass</source>
            <translation>таблица девиации повреждена в журнале компаса: её коэффициенты не описывают никакой компас</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: its coefficients describe no compass</source>
            <translation>{what}: повреждена в журнале компаса: её коэффициенты не описывают никакой компас</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: on compass heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>таблица девиации повреждена в журнале компаса: на КК {heading:03.0f}° её коэффициенты дают {now:+.2f}°, а выпущена она была с {sealed:+.2f}°. Она не показывается и не печатается; восстановите резервную копию (Файл → Восстановить из резервной копии) или импортируйте таблицу заново</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: on compass heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>{what}: повреждена в журнале компаса: на КК {heading:03.0f}° её коэффициенты дают {now:+.2f}°, а выпущена она была с {sealed:+.2f}°. Она не показывается и не печатается; восстановите резервную копию (Файл → Восстановить из резервной копии) или импортируйте таблицу заново</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: on magnetic heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>таблица девиации повреждена в журнале компаса: на МК {heading:03.0f}° её коэффициенты дают {now:+.2f}°, а выпущена она была с {sealed:+.2f}°. Она не показывается и не печатается; восстановите резервную копию (Файл → Восстановить из резервной копии) или импортируйте таблицу заново</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: on magnetic heading {heading:03.0f}° its coefficients give {now:+.2f}° where the card was issued with {sealed:+.2f}°. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>{what}: повреждена в журнале компаса: на МК {heading:03.0f}° её коэффициенты дают {now:+.2f}°, а выпущена она была с {sealed:+.2f}°. Она не показывается и не печатается; восстановите резервную копию (Файл → Восстановить из резервной копии) или импортируйте таблицу заново</translation>
        </message>
        <message>
            <source>the card is damaged in the compass log: {damage}. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>таблица девиации повреждена в журнале компаса: {damage}. Она не показывается и не печатается; восстановите резервную копию (Файл → Восстановить из резервной копии) или импортируйте таблицу заново</translation>
        </message>
        <message>
            <source>{what} is damaged in the compass log: {damage}. It is not shown or printed; restore a backup (File → Restore from backup) or import the card again</source>
            <translation>{what}: повреждена в журнале компаса: {damage}. Она не показывается и не печатается; восстановите резервную копию (Файл → Восстановить из резервной копии) или импортируйте таблицу заново</translation>
        </message>
        <message>
            <source>they give no finite deviation table</source>
            <translation>они не дают конечной таблицы девиации</translation>
        </message>
        <message>
            <source>{date} is not a date a card can have (1900–2100)</source>
            <translation>{date} — недопустимая дата для таблицы девиации (1900–2100)</translation>
        </message>
        <message>
            <source>expected the name of a body, got {name!r}; accepted: {bodies} (any case; ephem's spellings too)</source>
            <translation>ожидалось название светила, получено {name!r}; допустимы: {bodies} (любым регистром; также написания ephem)</translation>
        </message>
        <message>
            <source>{name!r} is not a body this program knows; accepted: {bodies} (any case; ephem's spellings too)</source>
            <translation>{name!r} — светило, неизвестное программе; допустимы: {bodies} (любым регистром; также написания ephem)</translation>
        </message>
        <message>
            <source>expected a date and time in UTC, got {value!r}</source>
            <translation>ожидались дата и время UTC, получено {value!r}</translation>
        </message>
        <message>
            <source>{time} has no zone; give the time in UTC</source>
            <translation>у {time} не указан пояс; укажите время UTC</translation>
        </message>
        <message>
            <source>{time} is outside 1900–2100</source>
            <translation>{time} вне 1900–2100</translation>
        </message>
        <message>
            <source>expected a Position, got {value!r}</source>
            <translation>ожидалось место (Position), получено {value!r}</translation>
        </message>
        <message>
            <source>{value:g}° is at a geographic pole, where every direction is south or north: there is no true azimuth to take</source>
            <translation>{value:g}° — географический полюс, где любое направление — на юг или на север: истинного азимута нет</translation>
        </message>
        <message>
            <source>the sun is below the horizon from {position} at {time} (its centre at {altitude:.1f}°; a bearing needs it above {limit:g}°): check the time (UTC, not the ship's time), the date, the position and the body</source>
            <translation>Солнце под горизонтом в точке {position} в {time} (центр на высоте {altitude:.1f}°; для пеленга нужно выше {limit:g}°): проверьте время (UTC, а не судовое), дату, место и светило</translation>
        </message>
        <message>
            <source>{body} is below the horizon from {position} at {time} (its centre at {altitude:.1f}°; a bearing needs it above {limit:g}°): check the time (UTC, not the ship's time), the date, the position and the body</source>
            <translation>{body} под горизонтом в точке {position} в {time} (центр на высоте {altitude:.1f}°; для пеленга нужно выше {limit:g}°): проверьте время (UTC, а не судовое), дату, место и светило</translation>
        </message>
        <message>
            <source>expected a finite number, got {value!r}</source>
            <translation>ожидалось конечное число, получено {value!r}</translation>
        </message>
        <message>
            <source>expected a BodyAzimuth, got {value!r}</source>
            <translation>ожидался азимут светила (BodyAzimuth), получено {value!r}</translation>
        </message>
        <message>
            <source>{value:g}° is outside 0–360</source>
            <translation>{value:g}° вне 0–360</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±180°</source>
            <translation>{value:g}° за пределами ±180°</translation>
        </message>
        <message>
            <source>{bearing:g}° against a true azimuth of {azimuth:.1f}° gives a deviation of {deviation:+.1f}°, which no compass has; check the bearing, the body, the time and the sign of the variation</source>
            <translation>{bearing:g}° при истинном азимуте {azimuth:.1f}° дают девиацию {deviation:+.1f}°, какой не бывает ни у одного компаса; проверьте пеленг, светило, время и знак склонения</translation>
        </message>
        <message>
            <source>coefficient must be a finite number, got {value!r}</source>
            <translation>коэффициент должен быть конечным числом; получено {value!r}</translation>
        </message>
        <message>
            <source>the classical formulas need exactly eight deviations</source>
            <translation>классическим формулам нужны ровно восемь девиаций</translation>
        </message>
        <message>
            <source>λ = 1 + (a + e)/2 and H must be positive</source>
            <translation>λ = 1 + (a + e)/2 и H должны быть положительными</translation>
        </message>
        <message>
            <source>give exactly one of the compass, magnetic or true heading</source>
            <translation>укажите ровно один курс: компасный, магнитный или истинный</translation>
        </message>
        <message>
            <source>must be a finite angle within ±180°</source>
            <translation>должно быть конечным углом в пределах ±180°</translation>
        </message>
        <message>
            <source>{date} is outside 1900–2100</source>
            <translation>{date} вне 1900–2100</translation>
        </message>
        <message>
            <source>expected a date like 2026-12-14, got {value!r}</source>
            <translation>ожидалась дата вида 2026-12-14, получено {value!r}</translation>
        </message>
        <message>
            <source>expected a date, a time or a decimal year like 2026.95, got {value!r}</source>
            <translation>ожидались дата, время или десятичный год вида 2026,95, получено {value!r}</translation>
        </message>
        <message>
            <source>{value!r} is not a decimal year in 1900–2100, like 2026.95</source>
            <translation>{value!r} — не десятичный год в 1900–2100 вида 2026,95</translation>
        </message>
        <message>
            <source>expected a height in km like 0.0, got {value!r}</source>
            <translation>ожидалась высота в км вида 0,0, получено {value!r}</translation>
        </message>
        <message>
            <source>{value!r} km is outside the model's heights, −1 km to 850 km above the ellipsoid; a ship is at 0</source>
            <translation>{value!r} км вне высот модели — от −1 до 850 км над эллипсоидом; судно находится на 0</translation>
        </message>
        <message>
            <source>{value:g}° is not a deviation coefficient (they lie within ±{limit:g}°); write degrees, like 2.5</source>
            <translation>{value:g}° — не коэффициент девиации (они в пределах ±{limit:g}°); введите градусы, например 2.5</translation>
        </message>
        <message>
            <source>λ must be positive, got {value:g}</source>
            <translation>λ должен быть положительным; получено {value:g}</translation>
        </message>
        <message>
            <source>λ = {value:g} is not a shielding coefficient (they lie near 0.7–1.0)</source>
            <translation>λ = {value:g} — не коэффициент экранирования (он около 0,7–1,0)</translation>
        </message>
        <message>
            <source>{value:g} is not a deflector reading (at most {limit:g}); write it like {example}</source>
            <translation>{value:g} — не отсчёт дефлектора (не более {limit:g}); введите, например: {example}</translation>
        </message>
        <message>
            <source>needs "coefficients" (or an old card's "harmonics" or "table")</source>
            <translation>нужны "coefficients" (или "harmonics" либо "table" старой таблицы девиации)</translation>
        </message>
        <message>
            <source>{given:+.3f}° contradicts the coefficients, whose harmonic {name} is {computed:+.3f}°; give one of them, or export the card again</source>
            <translation>{given:+.3f}° противоречит коэффициентам, у которых гармоника {name} равна {computed:+.3f}°; оставьте что-то одно или экспортируйте таблицу заново</translation>
        </message>
        <message>
            <source>{deviation:+.2f}° on {heading:05.1f}° contradicts the coefficients, which give {computed:+.2f}° there; give one of them</source>
            <translation>{deviation:+.2f}° на {heading:05.1f}° противоречит коэффициентам, которые дают там {computed:+.2f}°; оставьте что-то одно</translation>
        </message>
        <message>
            <source>has no observations</source>
            <translation>нет наблюдений</translation>
        </message>
        <message>
            <source>needs at least one reading of the deflector ashore, like [44.5, 44.3]</source>
            <translation>нужен хотя бы один отсчёт дефлектора на берегу, например [44.5, 44.3]</translation>
        </message>
        <message>
            <source>an error must be ≥ 0, got {value:g}</source>
            <translation>ошибка должна быть ≥ 0; получено {value:g}</translation>
        </message>
        <message>
            <source>{value:g}° is not the error of a deviation reading (at most {limit:g}°); write it like 0.5</source>
            <translation>{value:g}° — не ошибка отсчёта девиации (не более {limit:g}°); введите, например, 0,5</translation>
        </message>
        <message>
            <source>{value:g} is not a relative error (write 1 % as 0.01)</source>
            <translation>{value:g} — не относительная ошибка (1 % пишется как 0,01)</translation>
        </message>
        <message>
            <source>a number of {digits} digits is far too large; check the value</source>
            <translation>число из {digits} цифр слишком велико; проверьте значение</translation>
        </message>
        <message>
            <source>duplicate key {key!r} in the document; give each key once</source>
            <translation>ключ {key!r} повторяется в документе; указывайте каждый ключ один раз</translation>
        </message>
        <message>
            <source>duplicate key {key!r} in {path}; give each key once</source>
            <translation>ключ {key!r} повторяется в {path}; указывайте каждый ключ один раз</translation>
        </message>
        <message>
            <source>the number is too large to be represented; check the value</source>
            <translation>число слишком велико для представления; проверьте значение</translation>
        </message>
        <message>
            <source>{constant} is not a number; write a finite number</source>
            <translation>{constant} — не число; введите конечное число</translation>
        </message>
        <message>
            <source>the file is not text (UTF-8 JSON expected)</source>
            <translation>файл не текстовый (ожидался JSON в UTF-8)</translation>
        </message>
        <message>
            <source>not valid JSON: {reason} at line {line}, column {column}</source>
            <translation>неверный JSON: {reason} в строке {line}, столбце {column}</translation>
        </message>
        <message>
            <source>the JSON is nested too deeply</source>
            <translation>слишком глубокая вложенность JSON</translation>
        </message>
        <message>
            <source>not valid JSON: {reason}</source>
            <translation>неверный JSON: {reason}</translation>
        </message>
        <message>
            <source>expected an object {{…}}, got {kind}</source>
            <translation>ожидался объект {{…}}; получено {kind}</translation>
        </message>
        <message>
            <source>is missing</source>
            <translation>отсутствует</translation>
        </message>
        <message>
            <source>expected a list […], got {kind}</source>
            <translation>ожидался список […]; получено {kind}</translation>
        </message>
        <message>
            <source>expected a number like {example}, got {kind}</source>
            <translation>ожидалось число, например {example}; получено {kind}</translation>
        </message>
        <message>
            <source>expected a finite number like {example}, got {kind}</source>
            <translation>ожидалось конечное число, например {example}; получено {kind}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for {what}; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} ({what}); введите, например: {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g}; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g}; введите, например: {example}</translation>
        </message>
        <message>
            <source>expected a whole number from {low} to {high} like {example}, got {value:g}</source>
            <translation>ожидалось целое число от {low} до {high}, например {example}; получено {value:g}</translation>
        </message>
        <message>
            <source>must be positive, got {value:g}</source>
            <translation>должно быть положительным, получено {value:g}</translation>
        </message>
        <message>
            <source>expected an angle in degrees, got {kind}</source>
            <translation>ожидался угол в градусах; получено {kind}</translation>
        </message>
        <message>
            <source>nothing (null)</source>
            <translation>ничего (null)</translation>
        </message>
        <message>
            <source>{value} (a truth value)</source>
            <translation>{value} (логическое значение)</translation>
        </message>
        <message>
            <source>an object {…}</source>
            <translation>объект {…}</translation>
        </message>
        <message>
            <source>a list […]</source>
            <translation>список […]</translation>
        </message>
        <message>
            <source>the text {text}</source>
            <translation>текст {text}</translation>
        </message>
        <message>
            <source>expected a number of degrees, got {value!r}</source>
            <translation>ожидалось число градусов; получено {value!r}</translation>
        </message>
        <message>
            <source>must be between {low:g}° and {high:g}°, got {value:g}</source>
            <translation>должен быть от {low:g}° до {high:g}°; получено {value:g}</translation>
        </message>
        <message>
            <source>coefficients so large that no compass could settle: the compass heading would not increase steadily with the magnetic heading (A={A:.3g}°, B={B:.3g}°, C={C:.3g}°, D={D:.3g}°, E={E:.3g}°)</source>
            <translation>коэффициенты так велики, что ни один компас не встал бы на курс: компасный курс не возрастал бы монотонно с магнитным (A={A:.3g}°, B={B:.3g}°, C={C:.3g}°, D={D:.3g}°, E={E:.3g}°)</translation>
        </message>
        <message>
            <source>no settled compass has these approximate coefficients</source>
            <translation>ни у одного устойчивого компаса нет таких приближённых коэффициентов</translation>
        </message>
        <message>
            <source>no compass that could settle has these approximate coefficients (A={A:g}°, B={B:g}°, C={C:g}°, D={D:g}°, E={E:g}°)</source>
            <translation>ни у одного компаса, способного встать на курс, нет таких приближённых коэффициентов (A={A:g}°, B={B:g}°, C={C:g}°, D={D:g}°, E={E:g}°)</translation>
        </message>
        <message>
            <source>the heading is invalid (mode {mode})</source>
            <translation>курс недостоверен (режим {mode})</translation>
        </message>
        <message>
            <source>the heading is typed in by hand, not measured (mode {mode})</source>
            <translation>курс введён вручную, а не измерен (режим {mode})</translation>
        </message>
        <message>
            <source>the heading is unknown (mode empty)</source>
            <translation>курс неизвестен (режим не указан)</translation>
        </message>
        <message>
            <source>the heading is unknown (mode {mode})</source>
            <translation>курс неизвестен (режим {mode})</translation>
        </message>
        <message>
            <source>no latitude (its field is empty or not ddmm.mm)</source>
            <translation>нет широты (поле пустое или не в виде ddmm.mm)</translation>
        </message>
        <message>
            <source>latitude {raw!r}: the minutes are not below 60</source>
            <translation>широта {raw!r}: минут не меньше 60</translation>
        </message>
        <message>
            <source>latitude without N or S</source>
            <translation>широта без N или S</translation>
        </message>
        <message>
            <source>no longitude (its field is empty or not ddmm.mm)</source>
            <translation>нет долготы (поле пустое или не в виде ddmm.mm)</translation>
        </message>
        <message>
            <source>longitude {raw!r}: the minutes are not below 60</source>
            <translation>долгота {raw!r}: минут не меньше 60</translation>
        </message>
        <message>
            <source>longitude without E or W</source>
            <translation>долгота без E или W</translation>
        </message>
        <message>
            <source>{value!r} is not a number</source>
            <translation>{value!r} — не число</translation>
        </message>
        <message>
            <source>{sentence} is not a magnetic compass's own heading (HDG): only that is corrected through the card</source>
            <translation>{sentence} — не собственный курс магнитного компаса (HDG): через таблицу девиации исправляется только он</translation>
        </message>
        <message>
            <source>no variation: the compass sends none and none is known for the ship's position</source>
            <translation>нет склонения: компас его не передаёт, и для места судна оно неизвестно</translation>
        </message>
        <message>
            <source>not text (bytes that are not ASCII): wrong baud rate?</source>
            <translation>не текст (байты вне ASCII): неверная скорость порта?</translation>
        </message>
        <message>
            <source>not ASCII text: wrong baud rate?</source>
            <translation>текст не в ASCII: неверная скорость порта?</translation>
        </message>
        <message>
            <source>a tag block (\…\) without its end</source>
            <translation>блок тегов (\…\) без конца</translation>
        </message>
        <message>
            <source>not an NMEA sentence (no $ at the start): {text}</source>
            <translation>не предложение NMEA (нет $ в начале): {text}</translation>
        </message>
        <message>
            <source>{length} characters: far too long for a sentence</source>
            <translation>символов: {length} — слишком длинно для предложения</translation>
        </message>
        <message>
            <source>no checksum (*hh at the end): the sentence may be cut</source>
            <translation>нет контрольной суммы (*hh в конце): предложение могло быть обрезано</translation>
        </message>
        <message>
            <source>bad checksum *{sent} (should be *{right}): the data are damaged</source>
            <translation>неверная контрольная сумма *{sent} (должна быть *{right}): данные повреждены</translation>
        </message>
        <message>
            <source>malformed: {error}</source>
            <translation>неверный формат: {error}</translation>
        </message>
        <message>
            <source>malformed sentence</source>
            <translation>предложение неверного формата</translation>
        </message>
        <message>
            <source>no heading (its field is empty): the instrument has none to give</source>
            <translation>нет курса (поле пустое): прибору нечего передать</translation>
        </message>
        <message>
            <source>heading {value:g} is not between 0 and 360</source>
            <translation>курс {value:g} не в пределах от 0 до 360</translation>
        </message>
        <message>
            <source>unit {unit!r}: an HDT heading is true (T)</source>
            <translation>единица {unit!r}: курс HDT — истинный (T)</translation>
        </message>
        <message>
            <source>unit {unit!r}: an HDM heading is magnetic (M)</source>
            <translation>единица {unit!r}: курс HDM — магнитный (M)</translation>
        </message>
        <message>
            <source>no valid position (status empty, not A)</source>
            <translation>нет достоверного места (статус пустой, а не A)</translation>
        </message>
        <message>
            <source>no valid position (status {status}, not A)</source>
            <translation>нет достоверного места (статус {status}, а не A)</translation>
        </message>
        <message>
            <source>no valid position (the receiver says: no fix)</source>
            <translation>нет достоверного места (приёмник сообщает: нет обсервации)</translation>
        </message>
        <message>
            <source>no valid position (fix quality empty)</source>
            <translation>нет достоверного места (качество обсервации не указано)</translation>
        </message>
        <message>
            <source>no valid position (fix quality {quality})</source>
            <translation>нет достоверного места (качество обсервации {quality})</translation>
        </message>
        <message>
            <source>no date and time (a field is empty)</source>
            <translation>нет даты и времени (поле пустое)</translation>
        </message>
        <message>
            <source>not a real date: {error}</source>
            <translation>несуществующая дата: {error}</translation>
        </message>
        <message>
            <source>the year {year} cannot be today's</source>
            <translation>{year} не может быть текущим годом</translation>
        </message>
        <message>
            <source>53°25.8'N 014°33.0'E, 53 25.8 N 14 33.0 E or 53.43 14.55</source>
            <translation>53°25,8'N 014°33,0'E; 53 25,8 N 14 33,0 E или 53,43 14,55</translation>
        </message>
        <message>
            <source>2026-12-14 02:05Z, 2026-12-14T02:05:30Z or 2026-12-14 03:05+01:00</source>
            <translation>2026-12-14 02:05Z; 2026-12-14T02:05:30Z или 2026-12-14 03:05+01:00</translation>
        </message>
        <message>
            <source>53°25.8'N, 53 25.8 N or 53.43</source>
            <translation>53°25,8'N; 53 25,8 N или 53,43</translation>
        </message>
        <message>
            <source>014°33.0'E, 14 33.0 E or 14.55</source>
            <translation>014°33,0'E; 14 33,0 E или 14,55</translation>
        </message>
        <message>
            <source>expected a text like {example}, got {value!r}</source>
            <translation>ожидался текст, например {example}; получено {value!r}</translation>
        </message>
        <message>
            <source>{value} is not between 90°S and 90°N</source>
            <translation>{value} не лежит между 90°S и 90°N</translation>
        </message>
        <message>
            <source>{value} is not between 180°W and 180°E</source>
            <translation>{value} не лежит между 180°W и 180°E</translation>
        </message>
        <message>
            <source>{text!r}: a latitude is N or S; write it like {example}</source>
            <translation>{text!r}: широта бывает N или S; введите, например: {example}</translation>
        </message>
        <message>
            <source>{text!r}: a longitude is E or W; write it like {example}</source>
            <translation>{text!r}: долгота бывает E или W; введите, например: {example}</translation>
        </message>
        <message>
            <source>{text!r} has both a sign and {letter}; give one, like {example}</source>
            <translation>в {text!r} указаны и знак, и {letter}; оставьте что-то одно, например: {example}</translation>
        </message>
        <message>
            <source>{text!r} is beyond {limit:g}°; write it like {example}</source>
            <translation>{text!r} больше {limit:g}°; введите, например: {example}</translation>
        </message>
        <message>
            <source>expected a number or a text like {example}, got {value!r}</source>
            <translation>ожидалось число или текст, например {example}; получено {value!r}</translation>
        </message>
        <message>
            <source>{text!r}: give the latitude first, then the longitude</source>
            <translation>{text!r}: сначала укажите широту, затем долготу</translation>
        </message>
        <message>
            <source>{text!r} has no zone; add Z for UTC or the zone, like {example}</source>
            <translation>в {text!r} нет часового пояса; добавьте Z для UTC или пояс, например: {example}</translation>
        </message>
        <message>
            <source>{text!r} is not a real date and time; write it like {example}</source>
            <translation>{text!r} — несуществующие дата и время; введите, например: {example}</translation>
        </message>
        <message>
            <source>{zone} is not a time zone; write it like {example}</source>
            <translation>{zone} — не часовой пояс; введите, например: {example}</translation>
        </message>
        <message>
            <source>{text!r} is outside 1900–2100</source>
            <translation>{text!r} вне 1900–2100</translation>
        </message>
        <message>
            <source>expected the card format's version number, like {version}, got {kind}</source>
            <translation>ожидался номер версии формата таблицы девиации, например {version}; получено {kind}</translation>
        </message>
        <message>
            <source>{value} is not a version of the card format (this program reads {version})</source>
            <translation>{value} — не версия формата таблицы девиации (программа читает версию {version})</translation>
        </message>
        <message>
            <source>expected the survey format's version number, like {version}, got {kind}</source>
            <translation>ожидался номер версии формата работ по девиации, например {version}; получено {kind}</translation>
        </message>
        <message>
            <source>{value} is not a version of the survey format (this program reads {version})</source>
            <translation>{value} — не версия формата работ по девиации (программа читает версию {version})</translation>
        </message>
        <message>
            <source>is longer than {limit} characters</source>
            <translation>длиннее {limit} символов</translation>
        </message>
        <message>
            <source>is not a single-heading update record: {reason}</source>
            <translation>не запись уточнения по одному курсу: {reason}</translation>
        </message>
        <message>
            <source>is not a record of corrector positions: {reason}</source>
            <translation>не запись положения уничтожителей: {reason}</translation>
        </message>
        <message>
            <source>is not a deviation card: {reason}</source>
            <translation>не таблица девиации: {reason}</translation>
        </message>
        <message>
            <source>version {value} was written by a newer compass_gui; update the program (this one reads version {version})</source>
            <translation>версия {value} записана более новой compass_gui; обновите программу (эта читает версию {version})</translation>
        </message>
        <message>
            <source>the year {year} is outside {first}–{last}; check the date</source>
            <translation>год {year} вне {first}–{last}; проверьте дату</translation>
        </message>
        <message>
            <source>expected a date like 2026-03-14, got {kind}</source>
            <translation>ожидалась дата вида 2026-03-14; получено {kind}</translation>
        </message>
        <message>
            <source>{text} is not a date like 2026-03-14</source>
            <translation>{text} — не дата вида 2026-03-14</translation>
        </message>
        <message>
            <source>expected a date and time like 2026-03-14T09:30:00, got {kind}</source>
            <translation>ожидались дата и время вида 2026-03-14T09:30:00; получено {kind}</translation>
        </message>
        <message>
            <source>{text} is not a date and time like 2026-03-14T09:30:00</source>
            <translation>{text} — не дата и время вида 2026-03-14T09:30:00</translation>
        </message>
        <message>
            <source>expected text, got {kind}</source>
            <translation>ожидался текст; получено {kind}</translation>
        </message>
        <message>
            <source>a vessel needs a name</source>
            <translation>у судна должно быть название</translation>
        </message>
        <message>
            <source>expected an object {…}</source>
            <translation>ожидался объект {…}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for an angle in degrees; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} для угла в градусах; введите, например: {example}</translation>
        </message>
        <message>
            <source>expected true or false, got {kind}</source>
            <translation>ожидалось true или false; получено {kind}</translation>
        </message>
        <message>
            <source>expected true, false or null, got {kind}</source>
            <translation>ожидалось true, false или null; получено {kind}</translation>
        </message>
        <message>
            <source>{name} must be a finite number, got {value!r}</source>
            <translation>{name} должно быть конечным числом; получено {value!r}</translation>
        </message>
        <message>
            <source>{value:g}° is not a deviation coefficient; write degrees, like 2.5</source>
            <translation>{value:g}° — не коэффициент девиации; введите градусы, например 2.5</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the horizontal intensity H in µT; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} для горизонтальной составляющей H в µT; введите, например: {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the vertical intensity Z in µT; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} для вертикальной составляющей Z в µT; введите, например: {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the dip in degrees; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} для наклонения в градусах; введите, например: {example}</translation>
        </message>
        <message>
            <source>is not a condition of a card (they are {keys})</source>
            <translation>не условие таблицы девиации (допустимы: {keys})</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for the residual tolerance in degrees; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} для допуска остаточной девиации в градусах; введите, например: {example}</translation>
        </message>
        <message>
            <source>this is a {text} file, not a deviation card</source>
            <translation>это файл {text}, а не таблица девиации</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for a latitude in degrees, north +; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} для широты в градусах (северная +); введите, например: {example}</translation>
        </message>
        <message>
            <source>{value:g} is outside {low:g}–{high:g} for a longitude in degrees, east +; write it like {example}</source>
            <translation>{value:g} вне {low:g}–{high:g} для долготы в градусах (восточная +); введите, например: {example}</translation>
        </message>
        <message>
            <source>expected {{"lat": 53.43, "lon": 14.55}} or a text like {example}, got {kind}</source>
            <translation>ожидалось {{"lat": 53.43, "lon": 14.55}} или текст, например {example}; получено {kind}</translation>
        </message>
        <message>
            <source>is not part of a position (lat, lon)</source>
            <translation>не часть координат (lat, lon)</translation>
        </message>
        <message>
            <source>expected a time like {example}, got {kind}</source>
            <translation>ожидалось время, например {example}; получено {kind}</translation>
        </message>
        <message>
            <source>this is not a compass_gui survey file ({text})</source>
            <translation>это не файл работ по девиации compass_gui ({text})</translation>
        </message>
        <message>
            <source>must be full, lambda or update</source>
            <translation>допустимо full, lambda или update</translation>
        </message>
        <message>
            <source>must be open, finished or abandoned</source>
            <translation>допустимо open, finished или abandoned</translation>
        </message>
        <message>
            <source>give both times with a time zone, or both without</source>
            <translation>укажите оба времени с часовым поясом или оба без него</translation>
        </message>
        <message>
            <source>{finished} is before the survey started ({started}); check the times</source>
            <translation>{finished} — раньше начала работ ({started}); проверьте время</translation>
        </message>
        <message>
            <source>must be one of {choices}</source>
            <translation>допустимо одно из: {choices}</translation>
        </message>
        <message>
            <source>{text!r} is not seven digits, like 9074729</source>
            <translation>{text!r} — не семь цифр (например, 9074729)</translation>
        </message>
        <message>
            <source>{number} fails its check digit; check the number</source>
            <translation>у {number} не сходится контрольная цифра; проверьте номер</translation>
        </message>
        <message>
            <source>{value} is not between {low:g} and {high:g}</source>
            <translation>{value} не лежит между {low:g} и {high:g}</translation>
        </message>
        <message>
            <source>λ = {value:g} is not a shielding coefficient</source>
            <translation>λ = {value:g} — не коэффициент экранирования</translation>
        </message>
        <message>
            <source>{value} is not a residual tolerance (between {low:g}° and {high:g}°)</source>
            <translation>{value} — не допуск остаточной девиации (от {low:g}° до {high:g}°)</translation>
        </message>
        <message>
            <source>the time of an observation must carry its zone (UTC)</source>
            <translation>время наблюдения должно быть с часовым поясом (UTC)</translation>
        </message>
        <message>
            <source>the time of a check must carry its zone (UTC)</source>
            <translation>время проверки должно быть с часовым поясом (UTC)</translation>
        </message>
        <message>
            <source>{value} is not a number</source>
            <translation>{value} — не число</translation>
        </message>
        <message>
            <source>{value:g}° is outside 0–360°</source>
            <translation>{value:g}° вне 0–360°</translation>
        </message>
        <message>
            <source>{value:g}° is beyond ±90°</source>
            <translation>{value:g}° выходит за ±90°</translation>
        </message>
        <message>
            <source>these readings give a deviation of {deviation:+.1f}°, which no compass has; check the bearings and the sign of the variation</source>
            <translation>эти отсчёты дают девиацию {deviation:+.1f}°, какой не бывает ни у одного компаса; проверьте пеленги и знак склонения</translation>
        </message>
        <message>
            <source>needs at least one reading of the deflector ashore</source>
            <translation>нужен хотя бы один отсчёт дефлектора на берегу</translation>
        </message>
        <message>
            <source>every reading must be a finite number</source>
            <translation>каждый отсчёт должен быть конечным числом</translation>
        </message>
        <message>
            <source>a deflector reading must be positive</source>
            <translation>отсчёт дефлектора должен быть положительным</translation>
        </message>
        <message>
            <source>{value:g} is no deflector reading</source>
            <translation>{value:g} — не отсчёт дефлектора</translation>
        </message>
        <message>
            <source>no deflector readings aboard were given</source>
            <translation>не даны отсчёты дефлектора на судне</translation>
        </message>
        <message>
            <source>the readings aboard must lie between {low:g} and {high:g} times the shore reading ({shore:g}); check that both are of the same deflector</source>
            <translation>отсчёты на судне должны составлять от {low:g} до {high:g} берегового отсчёта ({shore:g}); проверьте, что оба сняты одним дефлектором</translation>
        </message>
        <message>
            <source>the deviation on {heading} is missing; give the deviation on every heading, or the card's coefficients</source>
            <translation>нет девиации на КК {heading}; укажите девиацию на каждом курсе или коэффициенты таблицы</translation>
        </message>
        <message>
            <source>this ship's compass cannot settle on every heading (its heading does not increase steadily with the ship's)</source>
            <translation>компас этого судна не может установиться на каждом курсе (его курс не растёт монотонно с курсом судна)</translation>
        </message>
        <message>
            <source>λ = {value:g} is not a shielding coefficient (it lies below 2)</source>
            <translation>λ = {value:g} — не коэффициент экранирования (он меньше 2)</translation>
        </message>
        <message>
            <source>these readings give B = {B:+.1f}°, C = {C:+.1f}°, more than any settled compass could have; check the deviation's sign, the deflector readings and λ</source>
            <translation>эти отсчёты дают B = {B:+.1f}°, C = {C:+.1f}° — больше, чем возможно у устойчивого компаса; проверьте знак девиации, отсчёты дефлектора и λ</translation>
        </message>
        <message>
            <source>must be a finite number, got {value!r}</source>
            <translation>должно быть конечным числом, получено {value!r}</translation>
        </message>
        <message>
            <source>a deflector reading must be positive, got {value:g}</source>
            <translation>отсчёт дефлектора должен быть положительным, получено {value:g}</translation>
        </message>
        <message>
            <source>these headings cannot separate the five coefficients; observe on more different headings, spread round the compass</source>
            <translation>эти курсы не позволяют разделить пять коэффициентов; наблюдайте на большем числе разных курсов, распределённых по всему кругу</translation>
        </message>
        <message>
            <source>a-priori errors must be positive</source>
            <translation>априорные ошибки должны быть положительными</translation>
        </message>
        <message>
            <source>fewer headings than unknowns: the five coefficients need deviations on at least five different compass headings, got {count}</source>
            <translation>курсов меньше, чем неизвестных: для пяти коэффициентов нужны девиации хотя бы на пяти разных компасных курсах, получено {count}</translation>
        </message>
        <message>
            <source>must be a positive reading, got {value:g}</source>
            <translation>должен быть положительный отсчёт, получено {value:g}</translation>
        </message>
        <message>
            <source>the fit did not converge</source>
            <translation>подбор не сошёлся</translation>
        </message>
        <message>
            <source>these observations fit no compass that could settle on every heading; check the signs (easterly positive) and the headings</source>
            <translation>эти наблюдения не соответствуют ни одному компасу, устойчивому на всех курсах; проверьте знаки (восточная положительна) и курсы</translation>
        </message>
        <message>
            <source>these readings give λ = {value:.4g}, which no compass has (λ lies between 0 and 2, usually 0.6–1.1): check the shore reading and the deflector readings aboard</source>
            <translation>эти отсчёты дают λ = {value:.4g}, какого не бывает ни у одного компаса (λ лежит между 0 и 2, обычно 0,6–1,1): проверьте береговой отсчёт и отсчёты дефлектора на судне</translation>
        </message>
        <message>
            <source>cannot be read ({reason})</source>
            <translation>не читается ({reason})</translation>
        </message>
        <message>
            <source>the backup {final} does not check out ({problem}); the older backups were kept</source>
            <translation>резервная копия {final} не прошла проверку ({problem}); прежние копии сохранены</translation>
        </message>
        <message>
            <source>the copy does not check out ({problem})</source>
            <translation>копия не прошла проверку ({problem})</translation>
        </message>
        <message>
            <source>could not write a backup in {folder}: {reason}; the compass log itself is unchanged</source>
            <translation>не удалось записать резервную копию в {folder}: {reason}; сам журнал компаса не изменён</translation>
        </message>
        <message>
            <source>the backup {path} cannot be restored: {why}; the compass log was not changed</source>
            <translation>резервную копию {path} восстановить нельзя: {why}; журнал компаса не изменён</translation>
        </message>
        <message>
            <source>the file is not there any more</source>
            <translation>файла больше нет</translation>
        </message>
        <message>
            <source>it is damaged ({problem})</source>
            <translation>она повреждена ({problem})</translation>
        </message>
        <message>
            <source>it is not a compass log</source>
            <translation>это не журнал компаса</translation>
        </message>
        <message>
            <source>it was written by a newer compass-gui</source>
            <translation>она записана более новой версией compass-gui</translation>
        </message>
        <message>
            <source>the disk is full</source>
            <translation>диск заполнен</translation>
        </message>
        <message>
            <source>the disk is read-only</source>
            <translation>диск только для чтения</translation>
        </message>
        <message>
            <source>access was refused</source>
            <translation>в доступе отказано</translation>
        </message>
        <message>
            <source>could not write the backup {path}: {reason}; the compass log itself is unchanged</source>
            <translation>не удалось записать резервную копию {path}: {reason}; сам журнал компаса не изменён</translation>
        </message>
        <message>
            <source>the compass log {path} is read-only ({why}); make it writable or start with --data-dir on another folder</source>
            <translation>журнал компаса {path} доступен только для чтения ({why}); разрешите запись или запустите с --data-dir в другой папке</translation>
        </message>
        <message>
            <source>the compass log is read-only</source>
            <translation>журнал компаса доступен только для чтения</translation>
        </message>
        <message>
            <source>another program is using the compass log</source>
            <translation>журнал компаса занят другой программой</translation>
        </message>
        <message>
            <source>close it and try again</source>
            <translation>закройте её и повторите</translation>
        </message>
        <message>
            <source>the operating system refused access</source>
            <translation>операционная система отказала в доступе</translation>
        </message>
        <message>
            <source>check the file's permissions</source>
            <translation>проверьте права доступа к файлу</translation>
        </message>
        <message>
            <source>free some space and try again</source>
            <translation>освободите место и повторите</translation>
        </message>
        <message>
            <source>make it writable, or start with --data-dir on another folder</source>
            <translation>разрешите запись или запустите с --data-dir в другой папке</translation>
        </message>
        <message>
            <source>the disk could not be written</source>
            <translation>не удалось записать на диск</translation>
        </message>
        <message>
            <source>check that the disk is still there and works, then try again</source>
            <translation>проверьте, что диск подключён и исправен, и повторите</translation>
        </message>
        <message>
            <source>the compass log is damaged</source>
            <translation>журнал компаса повреждён</translation>
        </message>
        <message>
            <source>restart compass-gui: it sets the damaged log aside and offers the latest backup</source>
            <translation>перезапустите compass-gui: повреждённый журнал будет отложен и предложена последняя резервная копия</translation>
        </message>
        <message>
            <source>the file is not a compass log (not an SQLite database)</source>
            <translation>файл не является журналом компаса (не база данных SQLite)</translation>
        </message>
        <message>
            <source>restart compass-gui: it sets the file aside and offers the latest backup</source>
            <translation>перезапустите compass-gui: файл будет отложен и предложена последняя резервная копия</translation>
        </message>
        <message>
            <source>the file could not be opened</source>
            <translation>не удалось открыть файл</translation>
        </message>
        <message>
            <source>check that its folder exists and can be written</source>
            <translation>проверьте, что его папка существует и доступна для записи</translation>
        </message>
        <message>
            <source>the computer ran out of memory</source>
            <translation>компьютеру не хватило памяти</translation>
        </message>
        <message>
            <source>close other programs and try again</source>
            <translation>закройте другие программы и повторите</translation>
        </message>
        <message>
            <source>the record is too large</source>
            <translation>запись слишком велика</translation>
        </message>
        <message>
            <source>shorten it</source>
            <translation>сократите её</translation>
        </message>
        <message>
            <source>the file is too large for this system</source>
            <translation>файл слишком велик для этой системы</translation>
        </message>
        <message>
            <source>the compass log is closed</source>
            <translation>журнал компаса закрыт</translation>
        </message>
        <message>
            <source>the disk could not be read</source>
            <translation>не удалось прочитать диск</translation>
        </message>
        <message>
            <source>could not save to the compass log {path}</source>
            <translation>не удалось сохранить в журнал компаса {path}</translation>
        </message>
        <message>
            <source>could not save to the compass log</source>
            <translation>не удалось сохранить в журнал компаса</translation>
        </message>
        <message>
            <source>could not read the compass log {path}</source>
            <translation>не удалось прочитать журнал компаса {path}</translation>
        </message>
        <message>
            <source>could not read the compass log</source>
            <translation>не удалось прочитать журнал компаса</translation>
        </message>
        <message>
            <source>{what}: {reason}; nothing of this change was saved — {advice}</source>
            <translation>{what}: {reason}; из этого изменения ничего не сохранено — {advice}</translation>
        </message>
        <message>
            <source>{what}: {reason}; nothing of this change was saved</source>
            <translation>{what}: {reason}; из этого изменения ничего не сохранено</translation>
        </message>
        <message>
            <source>{what}: {reason} — {advice}</source>
            <translation>{what}: {reason} — {advice}</translation>
        </message>
        <message>
            <source>the change breaks a rule of the log ({error})</source>
            <translation>изменение нарушает правило журнала ({error})</translation>
        </message>
        <message>
            <source>the compass log in {folder} is open in another compass-gui; close that one first (two programs writing one log could lose readings)</source>
            <translation>журнал компаса в {folder} открыт в другом compass-gui; сначала закройте его (две программы, пишущие в один журнал, могут потерять отсчёты)</translation>
        </message>
        <message>
            <source>{what} has {records}; deleting it would delete them too</source>
            <translation>{what}: {records}; при удалении они тоже будут удалены</translation>
        </message>
        <message>
            <source>vessel {id}</source>
            <translation>судно {id}</translation>
        </message>
        <message>
            <source>compass {id}</source>
            <translation>компас {id}</translation>
        </message>
        <message>
            <source>card {id}</source>
            <translation>таблица {id}</translation>
        </message>
        <message>
            <source>survey {id}</source>
            <translation>работы по девиации {id}</translation>
        </message>
        <message>
            <source>check {id}</source>
            <translation>проверка {id}</translation>
        </message>
        <message>
            <source>observation {id}</source>
            <translation>наблюдение {id}</translation>
        </message>
        <message>
            <source>the vessel has not been stored yet</source>
            <translation>судно ещё не сохранено</translation>
        </message>
        <message>
            <source>the compass has not been stored yet</source>
            <translation>компас ещё не сохранён</translation>
        </message>
        <message>
            <source>the card has not been stored yet</source>
            <translation>таблица ещё не сохранена</translation>
        </message>
        <message>
            <source>the survey has not been stored yet</source>
            <translation>работы по девиации ещё не сохранены</translation>
        </message>
        <message>
            <source>the check has not been stored yet</source>
            <translation>проверка ещё не сохранена</translation>
        </message>
        <message>
            <source>{what} is not in the compass log</source>
            <translation>{what} — нет в журнале компаса</translation>
        </message>
        <message>
            <source>expected a number of degrees, got {value}</source>
            <translation>ожидалось число градусов, получено {value}</translation>
        </message>
        <message>
            <source>a deflector reading is a positive number, not {value}</source>
            <translation>отсчёт дефлектора — положительное число, а не {value}</translation>
        </message>
        <message>
            <source>expected JSON text, got {value}</source>
            <translation>ожидался текст JSON, получено {value}</translation>
        </message>
        <message>
            <source>is missing, though {other} is given</source>
            <translation>отсутствует, хотя {other} указано</translation>
        </message>
        <message>
            <source>expected a time like {example}, got {value}</source>
            <translation>ожидалось время вида {example}, получено {value}</translation>
        </message>
        <message>
            <source>expected 0 or 1, got {value}</source>
            <translation>ожидалось 0 или 1, получено {value}</translation>
        </message>
        <message>
            <source>expected text, got {value}</source>
            <translation>ожидался текст, получено {value}</translation>
        </message>
        <message>
            <source>expected a JSON object, got {value}</source>
            <translation>ожидался объект JSON, получено {value}</translation>
        </message>
        <message>
            <source>expected a list of readings, got {value}</source>
            <translation>ожидался список отсчётов, получено {value}</translation>
        </message>
        <message>
            <source>expected a number, got {value}</source>
            <translation>ожидалось число, получено {value}</translation>
        </message>
        <message>
            <source>expected a compass's id, got {value}</source>
            <translation>ожидался номер компаса, получено {value}</translation>
        </message>
        <message>
            <source>expected one of {sources}, got {value}</source>
            <translation>ожидалось одно из: {sources}, получено {value}</translation>
        </message>
        <message>
            <source>vessel {name}</source>
            <translation>судно {name}</translation>
        </message>
        <message>
            <source>is already in the compass log (check {id})</source>
            <translation>уже есть в журнале компаса (проверка {id})</translation>
        </message>
        <message>
            <source>cannot be kept in the log ({error})</source>
            <translation>не может храниться в журнале ({error})</translation>
        </message>
        <message>
            <source>{value} are not readings</source>
            <translation>{value} — не отсчёты</translation>
        </message>
        <message>
            <source>cannot be read in the compass log ({error})</source>
            <translation>не читается в журнале компаса ({error})</translation>
        </message>
        <message>
            <source>the compass log {path} is damaged ({reason})</source>
            <translation>журнал компаса {path} повреждён ({reason})</translation>
        </message>
        <message>
            <source>it is on a read-only disk or file system</source>
            <translation>он на диске или в файловой системе только для чтения</translation>
        </message>
        <message>
            <source>its folder {folder} does not let this user create files, and the log needs its -wal and -shm journal files beside it</source>
            <translation>его папка {folder} не позволяет этому пользователю создавать файлы, а журналу нужны рядом файлы -wal и -shm</translation>
        </message>
        <message>
            <source>the file does not let this user write to it</source>
            <translation>файл не позволяет этому пользователю писать в него</translation>
        </message>
        <message>
            <source>it cannot be written</source>
            <translation>запись в него невозможна</translation>
        </message>
        <message>
            <source>its folder {folder} cannot be created ({why})</source>
            <translation>его папку {folder} создать нельзя ({why})</translation>
        </message>
        <message>
            <source>the file {path} is an SQLite database but not a compass log (it has the tables {tables}); move it out of {folder} or start with --data-dir on another folder</source>
            <translation>файл {path} — база данных SQLite, но не журнал компаса (в нём таблицы {tables}); уберите его из {folder} или запустите с --data-dir в другой папке</translation>
        </message>
        <message>
            <source>the file is another program's database</source>
            <translation>файл — база данных другой программы</translation>
        </message>
        <message>
            <source>the compass log {path} is damaged ({reason}) and could not be set aside ({why}); move it and its -wal and -shm out of {folder}, then start again</source>
            <translation>журнал компаса {path} повреждён ({reason}) и не может быть отложен ({why}); уберите его и его -wal и -shm из {folder} и запустите снова</translation>
        </message>
        <message>
            <source>its journal {name} cannot be read ({why})</source>
            <translation>его журнал транзакций {name} не читается ({why})</translation>
        </message>
        <message>
            <source>its journal {name} is not an SQLite journal</source>
            <translation>его журнал транзакций {name} — не журнал SQLite</translation>
        </message>
        <message>
            <source>its journal {name} is damaged</source>
            <translation>его журнал транзакций {name} повреждён</translation>
        </message>
        <message>
            <source>this compass log was written by a newer compass-gui (schema {version}, this program knows {known}); update the program to open it</source>
            <translation>этот журнал компаса записан более новой версией compass-gui (схема {version}, эта программа знает {known}); обновите программу, чтобы его открыть</translation>
        </message>
        <message>
            <source>the deviation is missing</source>
            <translation>нет девиации</translation>
        </message>
        <message>
            <source>give at least one reading, like 41.2 (several: 41.2 41.5 41.3)</source>
            <translation>введите хотя бы один отсчёт, например 41,2 (несколько: 41,2 41,5 41,3)</translation>
        </message>
        <message>
            <source>cannot read {text!r}; write readings like 41.2 41.5 41.3</source>
            <translation>не удаётся прочитать {text!r}; пишите отсчёты так: 41,2 41,5 41,3</translation>
        </message>
        <message>
            <source>a deflector reading must be a positive number, got {text!r}</source>
            <translation>отсчёт дефлектора должен быть положительным числом, получено {text!r}</translation>
        </message>
        <message>
            <source>{text} is no deflector reading (they lie far below 10⁷)</source>
            <translation>{text} — не отсчёт дефлектора (они намного меньше 10⁷)</translation>
        </message>
        <message>
            <source>is missing; choose the sun, Polaris or a star</source>
            <translation>не указано; выберите Солнце, Полярную или звезду</translation>
        </message>
        <message>
            <source>{message}; or the time alone, like 14:05</source>
            <translation>{message}; или только время, например 14:05</translation>
        </message>
        <message>
            <source>{text!r} is not a time of day; write it like {example}</source>
            <translation>{text!r} — не время суток; пишите так: {example}</translation>
        </message>
        <message>
            <source>is missing; write it like {example}</source>
            <translation>не указано; пишите так: {example}</translation>
        </message>
        <message>
            <source>unknown source {source!r}</source>
            <translation>неизвестный источник {source!r}</translation>
        </message>
        <message>
            <source>is needed to reduce this observation</source>
            <translation>нужен для обработки этого наблюдения</translation>
        </message>
        <message>
            <source>is needed for a celestial bearing (the azimuth depends on it); write it like {example}</source>
            <translation>нужны для пеленга светила (от них зависит азимут); пишите так: {example}</translation>
        </message>
        <message>
            <source>cannot read {text!r}; write a number like {example}</source>
            <translation>не удаётся прочитать {text!r}; введите число, например {example}</translation>
        </message>
        <message>
            <source>{value:g} is not between {low:g} and {high:g}; write a number like {example}</source>
            <translation>{value:g} вне пределов от {low:g} до {high:g}; введите число, например {example}</translation>
        </message>
        <message>
            <source>this survey cannot be resumed here</source>
            <translation>эти работы по девиации здесь продолжить нельзя</translation>
        </message>
        <message>
            <source>record the corrector's position for this step first</source>
            <translation>сначала запишите положение уничтожителя на этом шаге</translation>
        </message>
        <message>
            <source>observe the deviation on this step first</source>
            <translation>сначала определите девиацию на этом шаге</translation>
        </message>
        <message>
            <source>finish the step under way first</source>
            <translation>сначала завершите текущий шаг</translation>
        </message>
        <message>
            <source>no shore reading</source>
            <translation>нет отсчёта на берегу</translation>
        </message>
        <message>
            <source>{value:g} is not a plausible error</source>
            <translation>{value:g} — неправдоподобная ошибка</translation>
        </message>
        <message>
            <source>no observation has been entered yet</source>
            <translation>наблюдение ещё не введено</translation>
        </message>
        <message>
            <source>the observation is incomplete</source>
            <translation>наблюдение неполное</translation>
        </message>
        <message>
            <source>is too large to be a card or a survey</source>
            <translation>слишком велик для таблицы или работ по девиации</translation>
        </message>
        <message>
            <source>cannot be read ({why})</source>
            <translation>не читается ({why})</translation>
        </message>
        <message>
            <source>expected a card or a survey (a JSON object)</source>
            <translation>ожидалась таблица или работы по девиации (объект JSON)</translation>
        </message>
        <message>
            <source>must be one of {positions}</source>
            <translation>должно быть одно из: {positions}</translation>
        </message>
        <message>
            <source>there is no card in force to update</source>
            <translation>нет действующей таблицы для уточнения</translation>
        </message>
        <message>
            <source>B and C cannot be estimated: {message}</source>
            <translation>B и C оценить нельзя: {message}</translation>
        </message>
        <message>
            <source>this card is already in the compass log; nothing was added</source>
            <translation>эта таблица уже есть в журнале компаса; ничего не добавлено</translation>
        </message>
        <message>
            <source>this survey is already in the compass log; nothing was added</source>
            <translation>эти работы по девиации уже есть в журнале компаса; ничего не добавлено</translation>
        </message>
        <message>
            <source>a deflector reading aboard is compared with one ashore: give it (it is kept)</source>
            <translation>отсчёт дефлектора на судне сравнивается с береговым: укажите его (он сохраняется)</translation>
        </message>
    </context>
    <context>
        <name>InputField</name>
        <message>
            <source>monte_carlo</source>
            <translation>Монте-Карло</translation>
        </message>
        <message>
            <source>angle</source>
            <translation>угол</translation>
        </message>
        <message>
            <source>gyro error</source>
            <translation>поправка гирокомпаса</translation>
        </message>
        <message>
            <source>deviation</source>
            <translation>девиация</translation>
        </message>
        <message>
            <source>heading</source>
            <translation>курс</translation>
        </message>
        <message>
            <source>lambda</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>tolerance</source>
            <translation>допуск</translation>
        </message>
        <message>
            <source>force</source>
            <translation>отсчёт дефлектора</translation>
        </message>
        <message>
            <source>coefficients</source>
            <translation>коэффициенты</translation>
        </message>
        <message>
            <source>date</source>
            <translation>дата</translation>
        </message>
        <message>
            <source>valid until</source>
            <translation>действительна до</translation>
        </message>
        <message>
            <source>body</source>
            <translation>светило</translation>
        </message>
        <message>
            <source>time</source>
            <translation>время</translation>
        </message>
        <message>
            <source>compass bearing</source>
            <translation>компасный пеленг</translation>
        </message>
        <message>
            <source>variation</source>
            <translation>склонение</translation>
        </message>
        <message>
            <source>position</source>
            <translation>место судна</translation>
        </message>
        <message>
            <source>latitude</source>
            <translation>широта</translation>
        </message>
        <message>
            <source>azimuth</source>
            <translation>азимут</translation>
        </message>
        <message>
            <source>deviations</source>
            <translation>девиации</translation>
        </message>
        <message>
            <source>poisson</source>
            <translation>параметры Пуассона</translation>
        </message>
        <message>
            <source>height</source>
            <translation>высота</translation>
        </message>
        <message>
            <source>year</source>
            <translation>год</translation>
        </message>
        <message>
            <source>document</source>
            <translation>документ</translation>
        </message>
        <message>
            <source>step</source>
            <translation>шаг</translation>
        </message>
        <message>
            <source>NMEA</source>
            <translation>NMEA</translation>
        </message>
        <message>
            <source>longitude</source>
            <translation>долгота</translation>
        </message>
        <message>
            <source>kind</source>
            <translation>вид</translation>
        </message>
        <message>
            <source>status</source>
            <translation>состояние</translation>
        </message>
        <message>
            <source>IMO number</source>
            <translation>номер ИМО</translation>
        </message>
        <message>
            <source>vessel name</source>
            <translation>название судна</translation>
        </message>
        <message>
            <source>compass position</source>
            <translation>назначение компаса</translation>
        </message>
        <message>
            <source>card kind</source>
            <translation>вид таблицы девиации</translation>
        </message>
        <message>
            <source>residual tolerance</source>
            <translation>допуск остаточной девиации</translation>
        </message>
        <message>
            <source>observed</source>
            <translation>время наблюдения</translation>
        </message>
        <message>
            <source>source</source>
            <translation>источник</translation>
        </message>
        <message>
            <source>compass heading</source>
            <translation>компасный курс</translation>
        </message>
        <message>
            <source>transit</source>
            <translation>створ</translation>
        </message>
        <message>
            <source>object</source>
            <translation>удалённый ориентир</translation>
        </message>
        <message>
            <source>gyro</source>
            <translation>гирокомпас</translation>
        </message>
        <message>
            <source>gnss</source>
            <translation>GNSS</translation>
        </message>
        <message>
            <source>direct</source>
            <translation>девиация, введённая вручную</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>пеленг светила</translation>
        </message>
        <message>
            <source>true_bearing</source>
            <translation>истинный пеленг</translation>
        </message>
        <message>
            <source>compass_bearing</source>
            <translation>компасный пеленг</translation>
        </message>
        <message>
            <source>gyro_heading</source>
            <translation>гирокомпасный курс</translation>
        </message>
        <message>
            <source>gyro_error</source>
            <translation>поправка гирокомпаса</translation>
        </message>
        <message>
            <source>compass_heading</source>
            <translation>компасный курс</translation>
        </message>
        <message>
            <source>true_heading</source>
            <translation>истинный курс</translation>
        </message>
        <message>
            <source>observations</source>
            <translation>наблюдения</translation>
        </message>
        <message>
            <source>shore_force</source>
            <translation>береговой отсчёт дефлектора</translation>
        </message>
        <message>
            <source>compass_deg</source>
            <translation>компасный курс</translation>
        </message>
        <message>
            <source>deviation_deg</source>
            <translation>девиация</translation>
        </message>
        <message>
            <source>compass</source>
            <translation>компасный курс</translation>
        </message>
        <message>
            <source>sigma</source>
            <translation>ошибки приборов (σ)</translation>
        </message>
        <message>
            <source>Compass heading</source>
            <translation>Компасный курс</translation>
        </message>
        <message>
            <source>Deviation</source>
            <translation>Девиация</translation>
        </message>
        <message>
            <source>True bearing (chart)</source>
            <translation>Истинный пеленг (по карте)</translation>
        </message>
        <message>
            <source>Variation</source>
            <translation>Склонение</translation>
        </message>
        <message>
            <source>Compass bearing</source>
            <translation>Компасный пеленг</translation>
        </message>
        <message>
            <source>Gyro heading</source>
            <translation>Гирокомпасный курс</translation>
        </message>
        <message>
            <source>Gyro error</source>
            <translation>Поправка гирокомпаса</translation>
        </message>
        <message>
            <source>True heading</source>
            <translation>Истинный курс</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Отсчёты дефлектора</translation>
        </message>
        <message>
            <source>Body</source>
            <translation>Светило</translation>
        </message>
        <message>
            <source>Time (UTC)</source>
            <translation>Время (UTC)</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Место</translation>
        </message>
        <message>
            <source>deflector readings</source>
            <translation>отсчёты дефлектора</translation>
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
            <translation>Наклонение (°)</translation>
        </message>
        <message>
            <source>Circuits</source>
            <translation>Цепи</translation>
        </message>
        <message>
            <source>Remarks</source>
            <translation>Замечания</translation>
        </message>
        <message>
            <source>Observer</source>
            <translation>Наблюдатель</translation>
        </message>
        <message>
            <source>Shore readings</source>
            <translation>Отсчёты на берегу</translation>
        </message>
        <message>
            <source>Adjuster</source>
            <translation>Девиатор</translation>
        </message>
        <message>
            <source>error of the deviation</source>
            <translation>ошибка девиации</translation>
        </message>
        <message>
            <source>error of the force</source>
            <translation>ошибка дефлектора на судне</translation>
        </message>
        <message>
            <source>error of the shore</source>
            <translation>ошибка дефлектора на берегу</translation>
        </message>
        <message>
            <source>error of the lambda</source>
            <translation>ошибка λ</translation>
        </message>
        <message>
            <source>compass error book</source>
            <translation>журнал поправок компаса</translation>
        </message>
        <message>
            <source>deflector ashore</source>
            <translation>дефлектор на берегу</translation>
        </message>
    </context>
    <context>
        <name>LambdaWizard</name>
        <message>
            <source>The deflector aboard</source>
            <translation>Дефлектор на судне</translation>
        </message>
        <message>
            <source>On eight headings spread round the compass: the compass heading and the deflector's reading(s); the deviation if known (the card predicts it otherwise).</source>
            <translation>На восьми курсах по всему горизонту: компасный курс и отсчёт(ы) дефлектора; девиация, если известна (иначе — по таблице).</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Компасный курс (°)</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Отсчёты дефлектора</translation>
        </message>
        <message>
            <source>Mean reading</source>
            <translation>Средний отсчёт</translation>
        </message>
        <message>
            <source>Deviation (°)</source>
            <translation>Девиация (°)</translation>
        </message>
        <message>
            <source>Note</source>
            <translation>Примечание</translation>
        </message>
        <message>
            <source>from the card</source>
            <translation>по таблице</translation>
        </message>
        <message>
            <source>{done} of {needed} headings</source>
            <translation>{done} из {needed} курсов</translation>
        </message>
        <message>
            <source>λ from the deflector — {compass}</source>
            <translation>λ по дефлектору — {compass}</translation>
        </message>
    </context>
    <context>
        <name>Log</name>
        <message numerus="yes">
            <source>%n compass(es)</source>
            <translation>
                <numerusform>%n компас</numerusform>
                <numerusform>%n компаса</numerusform>
                <numerusform>%n компасов</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n card(s)</source>
            <translation>
                <numerusform>%n таблица</numerusform>
                <numerusform>%n таблицы</numerusform>
                <numerusform>%n таблиц</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n survey(s)</source>
            <translation>
                <numerusform>%n работа по девиации</numerusform>
                <numerusform>%n работы по девиации</numerusform>
                <numerusform>%n работ по девиации</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n observation(s)</source>
            <translation>
                <numerusform>%n наблюдение</numerusform>
                <numerusform>%n наблюдения</numerusform>
                <numerusform>%n наблюдений</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n check(s) of the compass error</source>
            <translation>
                <numerusform>%n проверка поправки компаса</numerusform>
                <numerusform>%n проверки поправки компаса</numerusform>
                <numerusform>%n проверок поправки компаса</numerusform>
            </translation>
        </message>
        <message>
            <source>nothing recorded</source>
            <translation>записей нет</translation>
        </message>
        <message>
            <source>position left out ({error})</source>
            <translation>место опущено ({error})</translation>
        </message>
        <message>
            <source>time left out ({error})</source>
            <translation>время опущено ({error})</translation>
        </message>
        <message>
            <source>[damaged in the compass log: {problems}]</source>
            <translation>[повреждено в журнале компаса: {problems}]</translation>
        </message>
        <message>
            <source>inputs left out ({error})</source>
            <translation>исходные данные опущены ({error})</translation>
        </message>
        <message>
            <source>deflector readings left out ({error})</source>
            <translation>отсчёты дефлектора опущены ({error})</translation>
        </message>
        <message>
            <source>shore reading left out ({error})</source>
            <translation>отсчёт на берегу опущен ({error})</translation>
        </message>
        <message>
            <source>observer left out ({error})</source>
            <translation>наблюдатель опущен ({error})</translation>
        </message>
        <message>
            <source>note left out ({error})</source>
            <translation>примечание опущено ({error})</translation>
        </message>
        <message>
            <source>taken as typed ({error})</source>
            <translation>принято как введённое вручную ({error})</translation>
        </message>
        <message>
            <source>excluded ({error})</source>
            <translation>исключено ({error})</translation>
        </message>
        <message>
            <source>(damaged in the compass log)</source>
            <translation>(повреждено в журнале компаса)</translation>
        </message>
        <message>
            <source>a stored value cannot be read ({error})</source>
            <translation>сохранённое значение не читается ({error})</translation>
        </message>
        <message>
            <source>the swing it was made from cannot be read ({error})</source>
            <translation>определение девиации, по которому она составлена, не читается ({error})</translation>
        </message>
    </context>
    <context>
        <name>MagnetSetEditor</name>
        <message>
            <source>size, e.g. 10 cm</source>
            <translation>размер, напр. 10 см</translation>
        </message>
        <message>
            <source>tray / distance below the card</source>
            <translation>гнездо / расстояние под картушкой</translation>
        </message>
        <message>
            <source>number of magnets</source>
            <translation>число магнитов</translation>
        </message>
        <message>
            <source> magnets</source>
            <translation> шт.</translation>
        </message>
    </context>
    <context>
        <name>MainWindow</name>
        <message>
            <source>Compass deviation — compass log</source>
            <translation>Девиация компаса — журнал компаса</translation>
        </message>
        <message>
            <source>&amp;Card</source>
            <translation>&amp;Таблица</translation>
        </message>
        <message>
            <source>&amp;History</source>
            <translation>&amp;История</translation>
        </message>
        <message>
            <source>&amp;Accuracy of an update</source>
            <translation>Т&amp;очность уточнения</translation>
        </message>
        <message>
            <source>Compass error &amp;book</source>
            <translation>&amp;Журнал поправок</translation>
        </message>
        <message>
            <source>Converter</source>
            <translation>Пересчёт курсов</translation>
        </message>
        <message>
            <source>Compass log: {folder}</source>
            <translation>Журнал компаса: {folder}</translation>
        </message>
        <message>
            <source>Not printed</source>
            <translation>Не напечатано</translation>
        </message>
        <message>
            <source>&amp;File</source>
            <translation>&amp;Файл</translation>
        </message>
        <message>
            <source>&amp;Import card or survey…</source>
            <translation>&amp;Импорт таблицы или работ…</translation>
        </message>
        <message>
            <source>&amp;Export card…</source>
            <translation>&amp;Экспорт таблицы…</translation>
        </message>
        <message>
            <source>Export the card's &amp;survey…</source>
            <translation>Экспорт &amp;работ по таблице…</translation>
        </message>
        <message>
            <source>&amp;Print card…</source>
            <translation>&amp;Печать таблицы…</translation>
        </message>
        <message>
            <source>Save card as P&amp;DF…</source>
            <translation>Со&amp;хранить таблицу в PDF…</translation>
        </message>
        <message>
            <source>Print survey &amp;report…</source>
            <translation>Печать &amp;отчёта о работах…</translation>
        </message>
        <message>
            <source>Save survey report as PD&amp;F…</source>
            <translation>Сохранить от&amp;чёт в PDF…</translation>
        </message>
        <message>
            <source>Restore from &amp;backup…</source>
            <translation>Восстановить из резервной &amp;копии…</translation>
        </message>
        <message>
            <source>Put a backup of the compass log back in its place</source>
            <translation>Вернуть на место резервную копию журнала компаса</translation>
        </message>
        <message>
            <source>&amp;Quit</source>
            <translation>В&amp;ыход</translation>
        </message>
        <message>
            <source>&amp;Vessel</source>
            <translation>&amp;Судно</translation>
        </message>
        <message>
            <source>Add &amp;vessel…</source>
            <translation>Добавить &amp;судно…</translation>
        </message>
        <message>
            <source>Add &amp;compass…</source>
            <translation>Добавить &amp;компас…</translation>
        </message>
        <message>
            <source>&amp;Edit…</source>
            <translation>&amp;Изменить…</translation>
        </message>
        <message>
            <source>&amp;Delete…</source>
            <translation>&amp;Удалить…</translation>
        </message>
        <message>
            <source>&amp;Compass</source>
            <translation>&amp;Компас</translation>
        </message>
        <message>
            <source>&amp;Full compensation…</source>
            <translation>&amp;Полная компенсация…</translation>
        </message>
        <message>
            <source>&amp;λ from the deflector…</source>
            <translation>&amp;λ по дефлектору…</translation>
        </message>
        <message>
            <source>&amp;Single-heading update…</source>
            <translation>&amp;Уточнение по одному курсу…</translation>
        </message>
        <message>
            <source>Procedures</source>
            <translation>Процедуры</translation>
        </message>
        <message>
            <source>V&amp;iew</source>
            <translation>&amp;Вид</translation>
        </message>
        <message>
            <source>&amp;Day</source>
            <translation>&amp;День</translation>
        </message>
        <message>
            <source>D&amp;usk</source>
            <translation>&amp;Сумерки</translation>
        </message>
        <message>
            <source>&amp;Night</source>
            <translation>&amp;Ночь</translation>
        </message>
        <message>
            <source>&amp;Tools</source>
            <translation>С&amp;ервис</translation>
        </message>
        <message>
            <source>&amp;Settings…</source>
            <translation>&amp;Настройки…</translation>
        </message>
        <message>
            <source>&amp;Heading feed…</source>
            <translation>&amp;Приём курса…</translation>
        </message>
        <message>
            <source>&amp;Help</source>
            <translation>Спр&amp;авка</translation>
        </message>
        <message>
            <source>&amp;Manual</source>
            <translation>&amp;Руководство</translation>
        </message>
        <message>
            <source>The manual, at the part about what is on screen</source>
            <translation>Руководство, в разделе о том, что на экране</translation>
        </message>
        <message>
            <source>&amp;About</source>
            <translation>&amp;О программе</translation>
        </message>
        <message>
            <source>Vessels and compasses</source>
            <translation>Суда и компасы</translation>
        </message>
        <message>
            <source>No compass recorded for this vessel yet: add one with “Add compass”.</source>
            <translation>Для этого судна ещё не записан ни один компас: добавьте его командой «Добавить компас».</translation>
        </message>
        <message>
            <source>No card yet for this compass. Start a full compensation, or import a card.</source>
            <translation>Для этого компаса ещё нет таблицы девиации. Начните полное уничтожение девиации или импортируйте таблицу.</translation>
        </message>
        <message>
            <source>Compass error book</source>
            <translation>Журнал поправок компаса</translation>
        </message>
        <message>
            <source>{vessel} — {compass}</source>
            <translation>{vessel} — {compass}</translation>
        </message>
        <message>
            <source>Not done</source>
            <translation>Не выполнено</translation>
        </message>
        <message>
            <source>Add vessel</source>
            <translation>Добавить судно</translation>
        </message>
        <message>
            <source>Add compass</source>
            <translation>Добавить компас</translation>
        </message>
        <message>
            <source>Edit vessel</source>
            <translation>Изменить судно</translation>
        </message>
        <message>
            <source>Edit compass</source>
            <translation>Изменить компас</translation>
        </message>
        <message>
            <source>the vessel {name}</source>
            <translation>судно {name}</translation>
        </message>
        <message>
            <source>Import a card or a survey</source>
            <translation>Импорт таблицы или работ</translation>
        </message>
        <message>
            <source>Cards and surveys (*.json);;All files (*)</source>
            <translation>Таблицы и работы (*.json);;Все файлы (*)</translation>
        </message>
        <message>
            <source>Reading {name}…</source>
            <translation>Чтение {name}…</translation>
        </message>
        <message>
            <source>Not imported</source>
            <translation>Не импортировано</translation>
        </message>
        <message>
            <source>{error}

Nothing was changed in the compass log.</source>
            <translation>{error}

В журнале компаса ничего не изменено.</translation>
        </message>
        <message>
            <source>Card of {date} added to {vessel}, {compass}.</source>
            <translation>Таблица от {date} добавлена: {vessel}, {compass}.</translation>
        </message>
        <message>
            <source>Survey added to {vessel}, {compass}.</source>
            <translation>Работы добавлены: {vessel}, {compass}.</translation>
        </message>
        <message>
            <source>Imported</source>
            <translation>Импортировано</translation>
        </message>
        <message>
            <source>Export the card</source>
            <translation>Экспорт таблицы</translation>
        </message>
        <message>
            <source>Cards (*.json)</source>
            <translation>Таблицы (*.json)</translation>
        </message>
        <message>
            <source>Card exported to {path}</source>
            <translation>Таблица экспортирована в {path}</translation>
        </message>
        <message>
            <source>Export the survey</source>
            <translation>Экспорт работ</translation>
        </message>
        <message>
            <source>Surveys (*.json)</source>
            <translation>Работы (*.json)</translation>
        </message>
        <message>
            <source>Survey exported to {path}</source>
            <translation>Работы экспортированы в {path}</translation>
        </message>
        <message>
            <source>Finish or close the procedure first.</source>
            <translation>Сначала завершите или закройте процедуру.</translation>
        </message>
        <message>
            <source>Restore from backup</source>
            <translation>Восстановление из резервной копии</translation>
        </message>
        <message>
            <source>There is no backup of the compass log yet.</source>
            <translation>Резервной копии журнала компаса ещё нет.</translation>
        </message>
        <message>
            <source>Restored {backup}.</source>
            <translation>Восстановлено: {backup}.</translation>
        </message>
        <message>
            <source>The log as it was is kept as {backup}.</source>
            <translation>Прежний журнал сохранён как {backup}.</translation>
        </message>
        <message>
            <source>New card issued on {date}.</source>
            <translation>Новая таблица выпущена {date}.</translation>
        </message>
        <message>
            <source>Not saved</source>
            <translation>Не сохранено</translation>
        </message>
        <message>
            <source>PDF (*.pdf)</source>
            <translation>PDF (*.pdf)</translation>
        </message>
        <message>
            <source>Save the card as PDF</source>
            <translation>Сохранить таблицу в PDF</translation>
        </message>
        <message>
            <source>Save the survey report as PDF</source>
            <translation>Сохранить отчёт о работах в PDF</translation>
        </message>
        <message>
            <source>Accuracy of a single-heading update</source>
            <translation>Точность уточнения по одному курсу</translation>
        </message>
        <message>
            <source>Save the error plot as PDF</source>
            <translation>Сохранить график ошибок в PDF</translation>
        </message>
        <message>
            <source>Save the compass error book as PDF</source>
            <translation>Сохранить журнал поправок компаса в PDF</translation>
        </message>
        <message>
            <source>New card from the book issued on {date} (B {b}, C {c}).</source>
            <translation>Новая таблица по журналу выпущена {date} (B {b}, C {c}).</translation>
        </message>
        <message>
            <source>New card from the book</source>
            <translation>Новая таблица по журналу</translation>
        </message>
        <message>
            <source>Issue a new card with B {b} and C {c} as the book finds them?</source>
            <translation>Выпустить новую таблицу с B {b} и C {c}, как их находит журнал?</translation>
        </message>
        <message>
            <source>&amp;Issue the card</source>
            <translation>&amp;Выпустить таблицу</translation>
        </message>
        <message>
            <source>&amp;Not now</source>
            <translation>&amp;Не сейчас</translation>
        </message>
        <message>
            <source>card {number} of {date}</source>
            <translation>таблица {number} от {date}</translation>
        </message>
        <message>
            <source>About</source>
            <translation>О программе</translation>
        </message>
        <message>
            <source>&lt;b&gt;Compass deviation&lt;/b&gt; {version}&lt;br&gt;Exact deviation model, swings on any headings, λ from the deflector, and E. M. Lushnikov's single-heading update of B and C.&lt;br&gt;Deviation is easterly positive.</source>
            <translation>&lt;b&gt;Девиация компаса&lt;/b&gt; {version}&lt;br&gt;Точная модель девиации, определение девиации на любых курсах, λ по дефлектору и уточнение B и C по одному курсу по методу Е. М. Лушникова.&lt;br&gt;Восточная девиация положительна.</translation>
        </message>
    </context>
    <context>
        <name>ManualWindow</name>
        <message>
            <source>Manual — Compass deviation</source>
            <translation>Руководство — Девиация компаса</translation>
        </message>
        <message>
            <source>Find in the manual — Enter or F3: next, Shift+Enter: previous</source>
            <translation>Поиск в руководстве — Enter или F3: далее, Shift+Enter: назад</translation>
        </message>
        <message>
            <source>&amp;Find:</source>
            <translation>&amp;Найти:</translation>
        </message>
        <message>
            <source>&amp;Previous</source>
            <translation>&amp;Предыдущее</translation>
        </message>
        <message>
            <source>&amp;Next</source>
            <translation>С&amp;ледующее</translation>
        </message>
        <message>
            <source>not found</source>
            <translation>не найдено</translation>
        </message>
    </context>
    <context>
        <name>Navigator</name>
        <message>
            <source>full compensation</source>
            <translation>полное уничтожение девиации</translation>
        </message>
        <message>
            <source>update on one heading</source>
            <translation>уточнение по одному курсу</translation>
        </message>
        <message>
            <source>λ</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>импорт</translation>
        </message>
        <message>
            <source>Standard compass</source>
            <translation>Главный компас</translation>
        </message>
        <message>
            <source>Steering compass</source>
            <translation>Путевой компас</translation>
        </message>
        <message>
            <source>Spare compass</source>
            <translation>Запасной компас</translation>
        </message>
        <message>
            <source>Card {number} · {date} · {kind}</source>
            <translation>Таблица {number} · {date} · {kind}</translation>
        </message>
        <message>
            <source>single-heading update</source>
            <translation>уточнение по одному курсу</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ по дефлектору</translation>
        </message>
        <message>
            <source>Unfinished: {kind} of {started}</source>
            <translation>Не завершено: {kind} от {started}</translation>
        </message>
        <message>
            <source>Not yet a card. Press Enter or double-click to resume it.</source>
            <translation>Таблица ещё не выпущена. Нажмите Enter или дважды щёлкните, чтобы продолжить.</translation>
        </message>
        <message>
            <source> (demo)</source>
            <translation> (демо)</translation>
        </message>
    </context>
    <context>
        <name>Printing</name>
        <message>
            <source>the printer could not be opened</source>
            <translation>не удалось открыть принтер</translation>
        </message>
        <message>
            <source>Saved {path}</source>
            <translation>Сохранено: {path}</translation>
        </message>
        <message>
            <source>Making the PDF…</source>
            <translation>Создание PDF…</translation>
        </message>
        <message>
            <source>Print preview</source>
            <translation>Предварительный просмотр</translation>
        </message>
        <message>
            <source>Preparing the pages…</source>
            <translation>Подготовка страниц…</translation>
        </message>
    </context>
    <context>
        <name>Procedures</name>
        <message>
            <source>binnacle secure and the lubber line on the fore-and-aft line</source>
            <translation>нактоуз закреплён, курсовая черта в диаметральной плоскости</translation>
        </message>
        <message>
            <source>Flinders bar set (length recorded)</source>
            <translation>Брусок Флиндерса установлен (длина записана)</translation>
        </message>
        <message>
            <source>spheres set and free of permanent magnetism</source>
            <translation>шары установлены и не намагничены</translation>
        </message>
        <message>
            <source>heeling magnet set</source>
            <translation>креновый магнит установлен</translation>
        </message>
        <message>
            <source>ship upright, on an even keel</source>
            <translation>судно без крена и дифферента</translation>
        </message>
        <message>
            <source>no moving iron near the compass (cranes, derricks, boats, cargo)</source>
            <translation>у компаса нет подвижного железа (краны, стрелы, шлюпки, груз)</translation>
        </message>
    </context>
    <context>
        <name>ReadingsPage</name>
        <message>
            <source>The deflector ashore</source>
            <translation>Дефлектор на берегу</translation>
        </message>
        <message>
            <source>Read the deflector ashore, away from any iron, as many times as you like; the readings are averaged.</source>
            <translation>Снимайте отсчёты дефлектора на берегу, вдали от железа, сколько угодно раз; отсчёты усредняются.</translation>
        </message>
        <message>
            <source>&amp;Add reading</source>
            <translation>&amp;Добавить отсчёт</translation>
        </message>
        <message>
            <source>Shore &amp;reading(s):</source>
            <translation>О&amp;тсчёт(ы) на берегу:</translation>
        </message>
        <message>
            <source>Entered (time)</source>
            <translation>Введено (время)</translation>
        </message>
        <message>
            <source>Deflector readings</source>
            <translation>Отсчёты дефлектора</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Не записано: {reason}</translation>
        </message>
        <message numerus="yes">
            <source>Shore: mean {mean:.2f} of %n reading(s), spread {spread:.2f}.</source>
            <translation>
                <numerusform>На берегу: среднее {mean:.2f} из %n отсчёта, разброс {spread:.2f}.</numerusform>
                <numerusform>На берегу: среднее {mean:.2f} из %n отсчётов, разброс {spread:.2f}.</numerusform>
                <numerusform>На берегу: среднее {mean:.2f} из %n отсчётов, разброс {spread:.2f}.</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>Shore: mean {mean:.2f} of %n reading(s).</source>
            <translation>
                <numerusform>На берегу: среднее {mean:.2f} из %n отсчёта.</numerusform>
                <numerusform>На берегу: среднее {mean:.2f} из %n отсчётов.</numerusform>
                <numerusform>На берегу: среднее {mean:.2f} из %n отсчётов.</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>Records</name>
        <message>
            <source>Standard compass</source>
            <translation>Главный компас</translation>
        </message>
        <message>
            <source>Steering compass</source>
            <translation>Путевой компас</translation>
        </message>
        <message>
            <source>Spare compass</source>
            <translation>Запасной компас</translation>
        </message>
        <message>
            <source>red end forward</source>
            <translation>красным концом в нос</translation>
        </message>
        <message>
            <source>red end aft</source>
            <translation>красным концом в корму</translation>
        </message>
        <message>
            <source>red end starboard</source>
            <translation>красным концом на правый борт</translation>
        </message>
        <message>
            <source>red end port</source>
            <translation>красным концом на левый борт</translation>
        </message>
        <message>
            <source>red end up</source>
            <translation>красным концом вверх</translation>
        </message>
        <message>
            <source>red end down</source>
            <translation>красным концом вниз</translation>
        </message>
        <message>
            <source>red end {direction}</source>
            <translation>красным концом: {direction}</translation>
        </message>
        <message>
            <source>{name}, S/N {serial}</source>
            <translation>{name}, зав. № {serial}</translation>
        </message>
        <message>
            <source>none</source>
            <translation>нет</translation>
        </message>
        <message>
            <source>Within tolerance: the card was off by at most {off:.1f}° (tolerance {tolerance:g}°); no adjustment.</source>
            <translation>В допуске: таблица расходилась не более чем на {off:.1f}° (допуск {tolerance:g}°); уничтожение девиации не требуется.</translation>
        </message>
        <message>
            <source>B and C restored with the correctors (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°); the check observation confirms the card.</source>
            <translation>B и C восстановлены уничтожителями (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°); контрольное наблюдение подтверждает таблицу.</translation>
        </message>
        <message>
            <source>B and C restored with the correctors (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°), NOT yet confirmed by a check observation: validity not extended.</source>
            <translation>B и C восстановлены уничтожителями (ΔB {dB:+.1f}°, ΔC {dC:+.1f}°), контрольным наблюдением ещё НЕ подтверждены: срок действия не продлён.</translation>
        </message>
        <message>
            <source>THE COMPASS NEEDS ADJUSTING: the card in force was off by up to {off:.1f}° (tolerance {tolerance:g}°); the correctors were not moved, this table has B and C as found. Validity not extended.</source>
            <translation>ТРЕБУЕТСЯ УНИЧТОЖЕНИЕ ДЕВИАЦИИ: действующая таблица расходилась до {off:.1f}° (допуск {tolerance:g}°); уничтожители не перемещались, в таблице B и C как определены. Срок действия не продлён.</translation>
        </message>
        <message>
            <source>The check observation does NOT confirm the card: swing the ship. Validity not extended.</source>
            <translation>Контрольное наблюдение НЕ подтверждает таблицу: определите девиацию на восьми курсах. Срок действия не продлён.</translation>
        </message>
    </context>
    <context>
        <name>Recovery</name>
        <message>
            <source>The compass log {original} was damaged ({reason}). It was set aside as {damaged} in {folder}, nothing was deleted, and a new, empty compass log was started.</source>
            <translation>Журнал компаса {original} был повреждён ({reason}). Он отложен как {damaged} в {folder}, ничего не удалено, начат новый, пустой журнал компаса.</translation>
        </message>
        <message>
            <source>{first} and {second}</source>
            <translation>{first} и {second}</translation>
        </message>
        <message>
            <source>The compass log {original} was damaged ({reason}). It was set aside as {damaged} (with {journals}) in {folder}, nothing was deleted, and a new, empty compass log was started.</source>
            <translation>Журнал компаса {original} был повреждён ({reason}). Он отложен как {damaged} (вместе с {journals}) в {folder}, ничего не удалено, начат новый, пустой журнал компаса.</translation>
        </message>
    </context>
    <context>
        <name>SettingsDialog</name>
        <message>
            <source>Settings</source>
            <translation>Настройки</translation>
        </message>
        <message>
            <source>System language</source>
            <translation>Язык системы</translation>
        </message>
        <message>
            <source>decimal degrees (12.5°)</source>
            <translation>градусы с десятыми (12,5°)</translation>
        </message>
        <message>
            <source>degrees and minutes (12°30′)</source>
            <translation>градусы и минуты (12°30′)</translation>
        </message>
        <message>
            <source>day</source>
            <translation>день</translation>
        </message>
        <message>
            <source>dusk</source>
            <translation>сумерки</translation>
        </message>
        <message>
            <source>night</source>
            <translation>ночь</translation>
        </message>
        <message>
            <source>A4</source>
            <translation>A4</translation>
        </message>
        <message>
            <source>Letter</source>
            <translation>Letter (США)</translation>
        </message>
        <message>
            <source>off</source>
            <translation>выкл.</translation>
        </message>
        <message>
            <source>UDP (the bridge network)</source>
            <translation>UDP (сеть мостика)</translation>
        </message>
        <message>
            <source>serial port</source>
            <translation>последовательный порт</translation>
        </message>
        <message>
            <source>on</source>
            <translation>вкл.</translation>
        </message>
    </context>
    <context>
        <name>Shielding</name>
        <message>
            <source>the simplified formula (the mean of the readings) assumes eight evenly spread headings; these are {count} ({headings})</source>
            <translation>упрощённая формула (среднее отсчётов) предполагает восемь равномерно распределённых курсов; здесь их {count} ({headings})</translation>
        </message>
        <message>
            <source>one heading gives λ but no estimate of its error</source>
            <translation>один курс даёт λ, но не оценку его ошибки</translation>
        </message>
    </context>
    <context>
        <name>StateCheck</name>
        <message>
            <source>{what} is not a set of typed texts</source>
            <translation>{what}: это не набор введённых текстов</translation>
        </message>
        <message>
            <source>entries is not an object</source>
            <translation>записи (entries) — не объект</translation>
        </message>
        <message>
            <source>the entry {prefix!r} has no known source</source>
            <translation>у записи {prefix!r} неизвестный источник</translation>
        </message>
        <message>
            <source>the entry {prefix!r}</source>
            <translation>запись {prefix!r}</translation>
        </message>
        <message>
            <source>what the observations carry has no known source</source>
            <translation>у данных, переносимых между наблюдениями, неизвестный источник</translation>
        </message>
        <message>
            <source>what the observations carry</source>
            <translation>данные, переносимые между наблюдениями</translation>
        </message>
        <message>
            <source>the checklist is not a set of ticks</source>
            <translation>перечень подготовки — не набор отметок</translation>
        </message>
        <message>
            <source>{what} is not a number</source>
            <translation>{what}: не число</translation>
        </message>
        <message>
            <source>{what} = {value!r} is out of range</source>
            <translation>{what} = {value!r}: вне допустимых пределов</translation>
        </message>
        <message>
            <source>the running estimate is not a set of coefficients</source>
            <translation>текущая оценка — не набор коэффициентов</translation>
        </message>
        <message>
            <source>estimate {name}</source>
            <translation>оценка {name}</translation>
        </message>
        <message>
            <source>Airy's steps are not a list of the sequence's steps</source>
            <translation>шаги способа Эри — не список шагов этого способа</translation>
        </message>
        <message>
            <source>Airy's step {step} is out of order</source>
            <translation>шаг {step} способа Эри не на своём месте</translation>
        </message>
        <message>
            <source>the compass heading of step {step}</source>
            <translation>компасный курс шага {step}</translation>
        </message>
        <message>
            <source>the deviation of step {step}</source>
            <translation>девиация шага {step}</translation>
        </message>
        <message>
            <source>step {step} does not say whether it was done</source>
            <translation>шаг {step}: не указано, выполнен ли он</translation>
        </message>
        <message>
            <source>step {step} is unfinished but later steps follow</source>
            <translation>шаг {step} не закончен, но за ним идут следующие</translation>
        </message>
        <message>
            <source>step {step} does not say whether the corrector moved</source>
            <translation>шаг {step}: не указано, перемещался ли уничтожитель</translation>
        </message>
        <message>
            <source>the corrector positions of step {step} are not a record</source>
            <translation>положение уничтожителей шага {step} — не запись</translation>
        </message>
        <message>
            <source>the corrector positions are not a record</source>
            <translation>положение уничтожителей — не запись</translation>
        </message>
        <message>
            <source>the corrector positions cannot be read</source>
            <translation>положение уничтожителей не читается</translation>
        </message>
        <message>
            <source>a yes/no value is not true or false</source>
            <translation>значение «да/нет» — не true и не false</translation>
        </message>
        <message>
            <source>the typed fields</source>
            <translation>введённые поля</translation>
        </message>
        <message>
            <source>no procedure is called {kind!r}</source>
            <translation>нет процедуры {kind!r}</translation>
        </message>
        <message>
            <source>its saved state is not an object</source>
            <translation>его сохранённое состояние — не объект</translation>
        </message>
        <message>
            <source>it was on a page {page!r} that this procedure does not have</source>
            <translation>он был на странице {page!r}, которой в этой процедуре нет</translation>
        </message>
    </context>
    <context>
        <name>SurveyReport</name>
        <message>
            <source>full compensation</source>
            <translation>полное уничтожение девиации</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ по дефлектору</translation>
        </message>
        <message>
            <source>single-heading update of B and C</source>
            <translation>уточнение B и C по одному курсу</translation>
        </message>
        <message>
            <source>Airy</source>
            <translation>Эри</translation>
        </message>
        <message>
            <source>swing</source>
            <translation>курсы</translation>
        </message>
        <message>
            <source>shore</source>
            <translation>берег</translation>
        </message>
        <message>
            <source>aboard</source>
            <translation>на судне</translation>
        </message>
        <message>
            <source>update</source>
            <translation>уточнение</translation>
        </message>
        <message>
            <source>check</source>
            <translation>контроль</translation>
        </message>
        <message>
            <source>transit</source>
            <translation>створ</translation>
        </message>
        <message>
            <source>object</source>
            <translation>ориентир</translation>
        </message>
        <message>
            <source>gyro</source>
            <translation>ГК</translation>
        </message>
        <message>
            <source>gnss</source>
            <translation>GNSS</translation>
        </message>
        <message>
            <source>direct</source>
            <translation>вручную</translation>
        </message>
        <message>
            <source>celestial</source>
            <translation>светило</translation>
        </message>
        <message>
            <source>open</source>
            <translation>открыты</translation>
        </message>
        <message>
            <source>finished</source>
            <translation>завершены</translation>
        </message>
        <message>
            <source>abandoned</source>
            <translation>прекращены</translation>
        </message>
        <message>
            <source>Time</source>
            <translation>Время</translation>
        </message>
        <message>
            <source>Phase</source>
            <translation>Этап</translation>
        </message>
        <message>
            <source>Compass</source>
            <translation>КК</translation>
        </message>
        <message>
            <source>Deviation</source>
            <translation>Девиация</translation>
        </message>
        <message>
            <source>From</source>
            <translation>Источник</translation>
        </message>
        <message>
            <source>Reduction</source>
            <translation>Вычисление</translation>
        </message>
        <message>
            <source>Deflector</source>
            <translation>Дефлектор</translation>
        </message>
        <message>
            <source>Note</source>
            <translation>Примечание</translation>
        </message>
        <message>
            <source>UTC, position</source>
            <translation>UTC, место</translation>
        </message>
        <message>
            <source>Position</source>
            <translation>Место</translation>
        </message>
        <message>
            <source>WITHDRAWN</source>
            <translation>ИСКЛЮЧЕНО</translation>
        </message>
        <message>
            <source>{vessel} — {compass} — survey of {date}</source>
            <translation>{vessel} — {compass} — работы по девиации от {date}</translation>
        </message>
        <message>
            <source>Compass survey report: {kind}</source>
            <translation>Отчёт о работах по девиации: {kind}</translation>
        </message>
        <message>
            <source>Vessel {name}</source>
            <translation>Судно {name}</translation>
        </message>
        <message>
            <source>, IMO {imo}</source>
            <translation>, IMO {imo}</translation>
        </message>
        <message>
            <source>, call sign {call_sign}</source>
            <translation>, позывной {call_sign}</translation>
        </message>
        <message>
            <source>Started {started}, finished {finished}; status {status}. Place: {place}. Observer: {observer}.</source>
            <translation>Начаты {started}, окончены {finished}; состояние: {status}. Место: {place}. Наблюдатель: {observer}.</translation>
        </message>
        <message>
            <source>Started {started}; status {status}. Place: {place}. Observer: {observer}.</source>
            <translation>Начаты {started}; состояние: {status}. Место: {place}. Наблюдатель: {observer}.</translation>
        </message>
        <message>
            <source>Observations as entered</source>
            <translation>Наблюдения в порядке ввода</translation>
        </message>
        <message>
            <source>Every observation in the order it was entered, with the source of the deviation and its reduction; withdrawn ones are kept and marked.</source>
            <translation>Все наблюдения в порядке ввода, с источником девиации и её вычислением; исключённые сохранены и помечены.</translation>
        </message>
        <message>
            <source>Entered: the time it was written into the log; UTC: the time it was observed.</source>
            <translation>Введено: время записи в журнал; UTC: время наблюдения.</translation>
        </message>
        <message>
            <source>Entered</source>
            <translation>Введено</translation>
        </message>
        <message>
            <source>Residual deviation of the card</source>
            <translation>Остаточная девиация по таблице</translation>
        </message>
        <message>
            <source>The card issued</source>
            <translation>Выпущенная таблица девиации</translation>
        </message>
        <message>
            <source>Card {number} of {date}: on the next page.</source>
            <translation>Таблица № {number} от {date}: на следующей странице.</translation>
        </message>
        <message>
            <source>Card of {date}: on the next page.</source>
            <translation>Таблица от {date}: на следующей странице.</translation>
        </message>
        <message>
            <source>Signatures</source>
            <translation>Подписи</translation>
        </message>
        <message>
            <source>Conditions of the swing</source>
            <translation>Условия определения девиации</translation>
        </message>
        <message>
            <source>{position} (first observation)</source>
            <translation>{position} (первое наблюдение)</translation>
        </message>
        <message>
            <source>{position} (first observation, {time})</source>
            <translation>{position} (первое наблюдение, {time})</translation>
        </message>
        <message>
            <source>Preparation</source>
            <translation>Подготовка</translation>
        </message>
        <message>
            <source>Airy's sequence</source>
            <translation>Способ Эри</translation>
        </message>
        <message>
            <source>Skipped: the correctors were left as they were.</source>
            <translation>Пропущено: уничтожители оставлены как были.</translation>
        </message>
        <message>
            <source>all</source>
            <translation>всю</translation>
        </message>
        <message>
            <source>half</source>
            <translation>половину</translation>
        </message>
        <message>
            <source>not moved</source>
            <translation>не перемещён</translation>
        </message>
        <message>
            <source>set</source>
            <translation>установлен</translation>
        </message>
        <message>
            <source>under way</source>
            <translation>в работе</translation>
        </message>
        <message>
            <source>Magnetic</source>
            <translation>МК</translation>
        </message>
        <message>
            <source>Corrects</source>
            <translation>Уничтожает</translation>
        </message>
        <message>
            <source>Removes</source>
            <translation>Убирает</translation>
        </message>
        <message>
            <source>Corrector</source>
            <translation>Уничтожитель</translation>
        </message>
        <message>
            <source>Position after the step</source>
            <translation>Положение после шага</translation>
        </message>
        <message>
            <source>Fit of the residual swing</source>
            <translation>Обработка остаточной девиации</translation>
        </message>
        <message>
            <source>No residual swing was observed.</source>
            <translation>Остаточная девиация не определялась.</translation>
        </message>
        <message>
            <source>The swing cannot be fitted: {error}.</source>
            <translation>Наблюдения не обрабатываются: {error}.</translation>
        </message>
        <message>
            <source>Exact</source>
            <translation>Точные</translation>
        </message>
        <message>
            <source>Std. error</source>
            <translation>СКО</translation>
        </message>
        <message>
            <source>Harmonics</source>
            <translation>Гармоники</translation>
        </message>
        <message>
            <source>Classical (8 headings)</source>
            <translation>Классические (8 курсов)</translation>
        </message>
        <message>
            <source>λ = {lam:.4f}{std} from the deflector (shore {shore:.2f}); M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</source>
            <translation>λ = {lam:.4f}{std} по дефлектору (на берегу {shore:.2f}); M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</translation>
        </message>
        <message numerus="yes">
            <source>σ of one deviation {sigma:.2f}° (%n degrees of freedom).</source>
            <translation>
                <numerusform>σ одной девиации {sigma:.2f}° (%n степень свободы).</numerusform>
                <numerusform>σ одной девиации {sigma:.2f}° (%n степени свободы).</numerusform>
                <numerusform>σ одной девиации {sigma:.2f}° (%n степеней свободы).</numerusform>
            </translation>
        </message>
        <message>
            <source>Observed</source>
            <translation>Наблюд.</translation>
        </message>
        <message>
            <source>Fitted</source>
            <translation>Расчётн.</translation>
        </message>
        <message>
            <source>Residual</source>
            <translation>Невязка</translation>
        </message>
        <message>
            <source>Standardised</source>
            <translation>Нормиров.</translation>
        </message>
        <message>
            <source>SUSPECT</source>
            <translation>СОМНИТЕЛЬНО</translation>
        </message>
        <message>
            <source>Not enough readings for λ.</source>
            <translation>Недостаточно отсчётов для λ.</translation>
        </message>
        <message>
            <source>λ cannot be computed: {error}.</source>
            <translation>λ не вычисляется: {error}.</translation>
        </message>
        <message>
            <source>λ exact (eq. 4) = {lam:.4f}{std}; by the seed's mean ΣH_k/(nH) = {mean:.4f} ({error:+.2f} %).</source>
            <translation>λ точный (ф. 4) = {lam:.4f}{std}; по среднему ΣH_k/(nH) = {mean:.4f} ({error:+.2f} %).</translation>
        </message>
        <message>
            <source>Known well enough for single-heading updates (needs {needs:.1f} %).</source>
            <translation>Известен достаточно точно для уточнения по одному курсу (нужно {needs:.1f} %).</translation>
        </message>
        <message>
            <source>NOT known well enough for single-heading updates (needs {needs:.1f} %).</source>
            <translation>Известен НЕдостаточно точно для уточнения по одному курсу (нужно {needs:.1f} %).</translation>
        </message>
        <message>
            <source>B and C on one heading</source>
            <translation>B и C по одному курсу</translation>
        </message>
        <message>
            <source>The update was not finished.</source>
            <translation>Уточнение не завершено.</translation>
        </message>
        <message>
            <source>Found now</source>
            <translation>Найдено</translation>
        </message>
        <message>
            <source>Δ = card − now</source>
            <translation>Δ = табл. − найд.</translation>
        </message>
    </context>
    <context>
        <name>Swing</name>
        <message>
            <source>λ = {value:.4f} is outside the usual {low:g}–{high:g}: check the shore reading (away from iron, the same deflector) and the readings aboard</source>
            <translation>λ = {value:.4f} вне обычных пределов {low:g}–{high:g}: проверьте береговой отсчёт (вдали от железа, тем же дефлектором) и отсчёты на судне</translation>
        </message>
        <message>
            <source>the readings do not fit a deviation curve: they scatter {sigma:.2f}° where ±{expected:g}° is expected (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the 99 % limit). Check the deviations and deflector readings for a sign entered the wrong way (E/W), a mistyped compass heading, a reading taken before the ship steadied, or magnetism that changed during the swing (heel, a crane, cargo moved)</source>
            <translation>отсчёты не ложатся на кривую девиации: разброс {sigma:.2f}° при ожидаемых ±{expected:g}° (χ² = {chi2:.1f} при {dof} степенях свободы, за пределом 99 %). Проверьте девиации и отсчёты дефлектора: знак, введённый наоборот (E/W), опечатку в компасном курсе, отсчёт до того, как судно легло на курс, или магнетизм, изменившийся во время работ (крен, кран, перемещённый груз)</translation>
        </message>
        <message>
            <source>the readings do not fit a deviation curve: they scatter {sigma:.2f}° where ±{expected:g}° is expected (χ² = {chi2:.1f} on {dof} degrees of freedom, beyond the 99 % limit). Check the deviations for a sign entered the wrong way (E/W), a mistyped compass heading, a reading taken before the ship steadied, or magnetism that changed during the swing (heel, a crane, cargo moved)</source>
            <translation>отсчёты не ложатся на кривую девиации: разброс {sigma:.2f}° при ожидаемых ±{expected:g}° (χ² = {chi2:.1f} при {dof} степенях свободы, за пределом 99 %). Проверьте девиации: знак, введённый наоборот (E/W), опечатку в компасном курсе, отсчёт до того, как судно легло на курс, или магнетизм, изменившийся во время работ (крен, кран, перемещённый груз)</translation>
        </message>
        <message>
            <source>no observations between {start} and {end}: the curve there is not checked by any reading</source>
            <translation>нет наблюдений между {start} и {end}: кривая там не проверена ни одним отсчётом</translation>
        </message>
        <message>
            <source>poor geometry: coefficient {name} is determined {factor:.1f} times worse than from {count} evenly spread headings</source>
            <translation>плохая геометрия: коэффициент {name} определён в {factor:.1f} раза хуже, чем по {count} равномерно распределённым курсам</translation>
        </message>
        <message>
            <source>no redundancy: the readings determine the coefficients exactly and cannot be checked against each other; observe on more headings</source>
            <translation>нет избыточности: отсчёты определяют коэффициенты точно и не могут быть проверены друг другом; наблюдайте на большем числе курсов</translation>
        </message>
        <message>
            <source>little redundancy: suspect readings are judged against the assumed ±{sigma:g}° only</source>
            <translation>малая избыточность: сомнительные отсчёты оцениваются только по принятым ±{sigma:g}°</translation>
        </message>
        <message>
            <source>suspect reading on {heading}: observed {observed:+.1f}°, the curve through the others gives {fitted:+.1f}° ({score:.1f}σ); check it or observe again</source>
            <translation>сомнительный отсчёт на КК {heading}: наблюдено {observed:+.1f}°, кривая по остальным даёт {fitted:+.1f}° ({score:.1f}σ); проверьте его или повторите наблюдение</translation>
        </message>
        <message>
            <source>residual deviation reaches {largest:+.1f}° near compass heading {heading}, beyond the {tolerance:g}° tolerance</source>
            <translation>остаточная девиация достигает {largest:+.1f}° около КК {heading}, больше допуска {tolerance:g}°</translation>
        </message>
        <message numerus="yes">
            <source>λ rests on deflector readings on only %n heading(s)</source>
            <translation>
                <numerusform>λ основан на отсчётах дефлектора лишь на %n курсе</numerusform>
                <numerusform>λ основан на отсчётах дефлектора лишь на %n курсах</numerusform>
                <numerusform>λ основан на отсчётах дефлектора лишь на %n курсах</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>UpdateWizard</name>
        <message>
            <source>Prefilled from the book's check of {utc}: check the values, they are from then.</source>
            <translation>Заполнено по проверке из журнала от {utc}: проверьте значения, они относятся к тому времени.</translation>
        </message>
        <message>
            <source>{c}: no change needed.</source>
            <translation>{c}: изменений не требуется.</translation>
        </message>
        <message>
            <source>&lt;b&gt;{c}: reduce by {amount}&lt;/b&gt; (Δ{c} = {delta}).</source>
            <translation>&lt;b&gt;{c}: уменьшить на {amount}&lt;/b&gt; (Δ{c} = {delta}).</translation>
        </message>
        <message>
            <source>&lt;b&gt;{c}: increase by {amount}&lt;/b&gt; (Δ{c} = {delta}).</source>
            <translation>&lt;b&gt;{c}: увеличить на {amount}&lt;/b&gt; (Δ{c} = {delta}).</translation>
        </message>
        <message>
            <source>With a corrector scale in degrees: lower its reading by {amount}.</source>
            <translation>Если у уничтожителя шкала в градусах: уменьшите отсчёт на {amount}.</translation>
        </message>
        <message>
            <source>With a corrector scale in degrees: raise its reading by {amount}.</source>
            <translation>Если у уничтожителя шкала в градусах: увеличьте отсчёт на {amount}.</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the fore-and-aft magnets laid red end forward (raise them or add one), or weaken those laid red end aft (lower them or take one out).</source>
            <translation>При отдельных магнитах: усильте продольные магниты, лежащие красным концом в нос (поднимите их или добавьте один), или ослабьте лежащие красным концом в корму (опустите их или выньте один).</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the fore-and-aft magnets laid red end aft (raise them or add one), or weaken those laid red end forward (lower them or take one out).</source>
            <translation>При отдельных магнитах: усильте продольные магниты, лежащие красным концом в корму (поднимите их или добавьте один), или ослабьте лежащие красным концом в нос (опустите их или выньте один).</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the athwartship magnets laid red end to port (raise them or add one), or weaken those laid red end to starboard (lower them or take one out).</source>
            <translation>При отдельных магнитах: усильте поперечные магниты, лежащие красным концом на левый борт (поднимите их или добавьте один), или ослабьте лежащие красным концом на правый борт (опустите их или выньте один).</translation>
        </message>
        <message>
            <source>With loose magnets: strengthen the athwartship magnets laid red end to starboard (raise them or add one), or weaken those laid red end to port (lower them or take one out).</source>
            <translation>При отдельных магнитах: усильте поперечные магниты, лежащие красным концом на правый борт (поднимите их или добавьте один), или ослабьте лежащие красным концом на левый борт (опустите их или выньте один).</translation>
        </message>
        <message>
            <source>Single-heading update — {compass}</source>
            <translation>Уточнение по одному курсу — {compass}</translation>
        </message>
    </context>
    <context>
        <name>VesselDialog</name>
        <message>
            <source>Vessel</source>
            <translation>Судно</translation>
        </message>
        <message>
            <source>e.g. Nordic Star</source>
            <translation>напр. Nordic Star</translation>
        </message>
        <message>
            <source>7 digits, e.g. 9074729</source>
            <translation>7 цифр, напр. 9074729</translation>
        </message>
        <message>
            <source>&amp;Name:</source>
            <translation>&amp;Название:</translation>
        </message>
        <message>
            <source>&amp;IMO number:</source>
            <translation>Номер &amp;ИМО:</translation>
        </message>
        <message>
            <source>&amp;Call sign:</source>
            <translation>&amp;Позывной:</translation>
        </message>
        <message>
            <source>A vessel needs a name.</source>
            <translation>Укажите название судна.</translation>
        </message>
        <message>
            <source>IMO number: {message}</source>
            <translation>Номер ИМО: {message}</translation>
        </message>
    </context>
    <context>
        <name>Workspace</name>
        <message>
            <source>Converted from an old card's table of {headings} headings: the exact curve departs from it by at most {largest:.2f}° (at {heading}).</source>
            <translation>Пересчитано из старой таблицы девиации на {headings} курсах: точная кривая отличается от неё не более чем на {largest:.2f}° (на {heading}).</translation>
        </message>
        <message>
            <source>From the compass error book: {checks} of {span} (ids {ids}), B and C re-estimated (B {b} ± {std_b:.2f}°, C {c} ± {std_c:.2f}°); A, D, E and λ from card {number} of {issued}.</source>
            <translation>По журналу поправок компаса: {checks} за {span} (номера {ids}), B и C оценены заново (B {b} ± {std_b:.2f}°, C {c} ± {std_c:.2f}°); A, D, E и λ из таблицы {number} от {issued}.</translation>
        </message>
        <message numerus="yes">
            <source>%n check(s)</source>
            <translation>
                <numerusform>%n проверка</numerusform>
                <numerusform>%n проверки</numerusform>
                <numerusform>%n проверок</numerusform>
            </translation>
        </message>
        <message>
            <source>it cannot be resumed here, so it was imported as ended: {why}</source>
            <translation>их нельзя продолжить здесь, поэтому они импортированы как завершённые: {why}</translation>
        </message>
    </context>
    <context>
        <name>Writer</name>
        <message>
            <source>page {number} of {total}</source>
            <translation>стр. {number} из {total}</translation>
        </message>
        <message>
            <source>{label}:</source>
            <translation>{label}:</translation>
        </message>
        <message>
            <source>Name: {name}</source>
            <translation>Ф. И. О.: {name}</translation>
        </message>
        <message>
            <source>Date:</source>
            <translation>Дата:</translation>
        </message>
        <message>
            <source>Signature:</source>
            <translation>Подпись:</translation>
        </message>
    </context>
    <context>
        <name>_Adjust</name>
        <message>
            <source>Restore B and C</source>
            <translation>Восстановление B и C</translation>
        </message>
        <message>
            <source>Move the B and C correctors; the ship stays on the same heading.</source>
            <translation>Переместите уничтожители B и C; судно остаётся на том же курсе.</translation>
        </message>
        <message>
            <source>I &amp;moved the correctors as asked</source>
            <translation>Я &amp;переместил уничтожители, как указано</translation>
        </message>
        <message>
            <source>I &amp;cannot move them now: a table with B and C as found (compass needs adjusting, validity not extended)</source>
            <translation>Я &amp;не могу переместить их сейчас: таблица с найденными B и C (нужно уничтожение девиации, срок не продлевается)</translation>
        </message>
        <message>
            <source>watch the compass: this corrector moves it most on this heading</source>
            <translation>следите за компасом: на этом курсе этот уничтожитель смещает его сильнее всего</translation>
        </message>
        <message>
            <source>watch the deflector: on this heading this corrector moves the compass little</source>
            <translation>следите за дефлектором: на этом курсе этот уничтожитель мало смещает компас</translation>
        </message>
        <message>
            <source>First move the fore-and-aft (B) magnets until the compass reads &lt;b&gt;{compass}&lt;/b&gt; and the deflector about &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</source>
            <translation>Сначала перемещайте продольные (B) магниты, пока компас не покажет &lt;b&gt;{compass}&lt;/b&gt;, а дефлектор — около &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</translation>
        </message>
        <message>
            <source>Then move the athwartship (C) magnets until the compass reads &lt;b&gt;{compass}&lt;/b&gt; and the deflector about &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</source>
            <translation>Затем перемещайте поперечные (C) магниты, пока компас не покажет &lt;b&gt;{compass}&lt;/b&gt;, а дефлектор — около &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</translation>
        </message>
        <message>
            <source>Move the athwartship (C) magnets until the compass reads &lt;b&gt;{compass}&lt;/b&gt; and the deflector about &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</source>
            <translation>Перемещайте поперечные (C) магниты, пока компас не покажет &lt;b&gt;{compass}&lt;/b&gt;, а дефлектор — около &lt;b&gt;{reading:.1f}&lt;/b&gt; ({watch}).</translation>
        </message>
        <message>
            <source>Keep the ship steady on the same heading (magnetic {magnetic}): the compass now reads {compass}. When both are set it reads {final} and the deflector about {reading:.1f}; the deviation there is then the card's {deviation}.</source>
            <translation>Держите судно на том же курсе (магнитный {magnetic}): компас сейчас показывает {compass}. Когда оба уничтожителя установлены, он покажет {final}, а дефлектор — около {reading:.1f}; девиация на этом курсе тогда равна табличной {deviation}.</translation>
        </message>
    </context>
    <context>
        <name>_Airy</name>
        <message>
            <source>Airy's sequence</source>
            <translation>Способ Эри</translation>
        </message>
        <message>
            <source>On each heading: steady on the magnetic heading, observe, then move the corrector as asked.</source>
            <translation>На каждом курсе: лягте на магнитный курс, определите девиацию, затем переместите уничтожитель, как указано.</translation>
        </message>
        <message>
            <source>&amp;Record the deviation</source>
            <translation>&amp;Записать девиацию</translation>
        </message>
        <message>
            <source>size and distance, e.g. 2 × 12 cm, 31 cm from the card</source>
            <translation>размер и расстояние, напр. 2 × 12 см, 31 см от картушки</translation>
        </message>
        <message>
            <source>Corrector &amp;set — next step</source>
            <translation>Уничтожитель &amp;установлен — следующий шаг</translation>
        </message>
        <message>
            <source>Corrector &amp;not moved</source>
            <translation>Уничтожитель &amp;не перемещён</translation>
        </message>
        <message>
            <source>S&amp;kip the rest of the sequence</source>
            <translation>Пропустить ост&amp;альные шаги</translation>
        </message>
        <message>
            <source>Position of the corrector now</source>
            <translation>Положение уничтожителя сейчас</translation>
        </message>
        <message>
            <source>Magnetic heading</source>
            <translation>Магнитный курс</translation>
        </message>
        <message>
            <source>Observed deviation (°)</source>
            <translation>Наблюдённая девиация (°)</translation>
        </message>
        <message>
            <source>Corrector</source>
            <translation>Уничтожитель</translation>
        </message>
        <message>
            <source>Change (°)</source>
            <translation>Изменение (°)</translation>
        </message>
        <message>
            <source>Set</source>
            <translation>Установлен</translation>
        </message>
        <message>
            <source>Not recorded: {reason}</source>
            <translation>Не записано: {reason}</translation>
        </message>
        <message>
            <source>Airy's sequence is done. Next: the residual swing.</source>
            <translation>Шаги способа Эри выполнены. Далее: определение остаточной девиации.</translation>
        </message>
        <message>
            <source>Step {n} of {total}: steady on &lt;b&gt;magnetic {heading:03.0f}° ({name})&lt;/b&gt;. The {corrector} remove all of the deviation. Expected here: about {expected}.</source>
            <translation>Шаг {n} из {total}: лягте на &lt;b&gt;магнитный курс {heading:03.0f}° ({name})&lt;/b&gt;. Уничтожитель: {corrector}; уничтожить всю девиацию. Ожидается здесь: около {expected}.</translation>
        </message>
        <message>
            <source>Step {n} of {total}: steady on &lt;b&gt;magnetic {heading:03.0f}° ({name})&lt;/b&gt;. The {corrector} remove half of the deviation. Expected here: about {expected}.</source>
            <translation>Шаг {n} из {total}: лягте на &lt;b&gt;магнитный курс {heading:03.0f}° ({name})&lt;/b&gt;. Уничтожитель: {corrector}; уничтожить половину девиации. Ожидается здесь: около {expected}.</translation>
        </message>
        <message>
            <source>Observed {observed} (compass {compass}). Remove all, {remove}, with the {corrector}: {advice}. Set it until the compass reads &lt;b&gt;{target}&lt;/b&gt;; then record the corrector's position.</source>
            <translation>Наблюдено {observed} (компас {compass}). Уничтожьте всю девиацию, {remove}, уничтожителем ({corrector}): {advice}. Устанавливайте, пока компас не покажет &lt;b&gt;{target}&lt;/b&gt;; затем запишите положение уничтожителя.</translation>
        </message>
        <message>
            <source>Observed {observed} (compass {compass}). Remove half, {remove}, with the {corrector}: {advice}. Set it until the compass reads &lt;b&gt;{target}&lt;/b&gt;; then record the corrector's position.</source>
            <translation>Наблюдено {observed} (компас {compass}). Уничтожьте половину девиации, {remove}, уничтожителем ({corrector}): {advice}. Устанавливайте, пока компас не покажет &lt;b&gt;{target}&lt;/b&gt;; затем запишите положение уничтожителя.</translation>
        </message>
        <message>
            <source>not moved</source>
            <translation>не перемещён</translation>
        </message>
        <message>
            <source>yes</source>
            <translation>да</translation>
        </message>
    </context>
    <context>
        <name>_Check</name>
        <message>
            <source>Check observation (optional)</source>
            <translation>Контрольное наблюдение (необязательно)</translation>
        </message>
        <message>
            <source>Observe the deviation once more, on this or another heading, to confirm the card. Leave empty to skip.</source>
            <translation>Определите девиацию ещё раз, на этом или другом курсе, чтобы подтвердить таблицу. Оставьте пустым, чтобы пропустить.</translation>
        </message>
        <message>
            <source>The card expects {expected} there; observed {observed}.</source>
            <translation>По таблице здесь {expected}; наблюдено {observed}.</translation>
        </message>
    </context>
    <context>
        <name>_Checklist</name>
        <message>
            <source>Preparation</source>
            <translation>Подготовка</translation>
        </message>
        <message>
            <source>Tick each when it is done.</source>
            <translation>Отмечайте каждый пункт по выполнении.</translation>
        </message>
        <message>
            <source>Binnacle secure, lubber line on the fore-and-aft line</source>
            <translation>Нактоуз закреплён, курсовая черта в диаметральной плоскости</translation>
        </message>
        <message>
            <source>Flinders bar set (length recorded)</source>
            <translation>Брусок Флиндерса установлен (длина записана)</translation>
        </message>
        <message>
            <source>Spheres set and free of permanent magnetism</source>
            <translation>Шары установлены и не имеют постоянного магнетизма</translation>
        </message>
        <message>
            <source>Heeling magnet set</source>
            <translation>Креновый магнит установлен</translation>
        </message>
        <message>
            <source>Ship upright, on an even keel</source>
            <translation>Судно без крена и дифферента</translation>
        </message>
        <message>
            <source>No moving iron near the compass (cranes, derricks, boats, cargo)</source>
            <translation>Рядом с компасом нет подвижного железа (краны, стрелы, шлюпки, груз)</translation>
        </message>
    </context>
    <context>
        <name>_Correctors</name>
        <message>
            <source>Final corrector positions</source>
            <translation>Окончательное положение уничтожителей</translation>
        </message>
        <message>
            <source>As they are now: they go on the card.</source>
            <translation>Как они стоят сейчас: это попадёт в таблицу.</translation>
        </message>
        <message>
            <source>length, e.g. 15 cm forward</source>
            <translation>длина, напр. 15 см в нос</translation>
        </message>
        <message>
            <source>e.g. 1, red end up, 26 cm below the card</source>
            <translation>напр. 1, красным концом вверх, 26 см под картушкой</translation>
        </message>
        <message>
            <source>Fore-and-aft magnets (&amp;B):</source>
            <translation>Продольные магниты (&amp;B):</translation>
        </message>
        <message>
            <source>Athwartship magnets (&amp;C):</source>
            <translation>Поперечные магниты (&amp;C):</translation>
        </message>
        <message>
            <source>&amp;Spheres (D):</source>
            <translation>&amp;Шары (D):</translation>
        </message>
        <message>
            <source>&amp;Flinders bar:</source>
            <translation>Брусок &amp;Флиндерса:</translation>
        </message>
        <message>
            <source>&amp;Heeling magnet:</source>
            <translation>&amp;Креновый магнит:</translation>
        </message>
        <message>
            <source>N&amp;ote:</source>
            <translation>П&amp;римечание:</translation>
        </message>
    </context>
    <context>
        <name>_Finish</name>
        <message>
            <source>The new card</source>
            <translation>Новая таблица девиации</translation>
        </message>
        <message>
            <source>Finish issues the card; the previous one stays in the log.</source>
            <translation>«Готово» выпускает таблицу; прежняя остаётся в журнале.</translation>
        </message>
        <message>
            <source>The card with λ</source>
            <translation>Таблица с λ</translation>
        </message>
        <message>
            <source>Finish stores λ on a new version of the compass's current card; the old one stays.</source>
            <translation>«Готово» записывает λ в новую версию текущей таблицы компаса; старая сохраняется.</translation>
        </message>
        <message>
            <source>The updated card</source>
            <translation>Уточнённая таблица</translation>
        </message>
        <message>
            <source>Finish makes a new card marked “updated on one heading”; the old card stays in the log.</source>
            <translation>«Готово» создаёт новую таблицу с отметкой «уточнена по одному курсу»; старая таблица остаётся в журнале.</translation>
        </message>
        <message>
            <source>&lt;b&gt;The check does not confirm the card: swing the ship.&lt;/b&gt;</source>
            <translation>&lt;b&gt;Контрольное наблюдение не подтверждает таблицу: определите девиацию на восьми курсах.&lt;/b&gt;</translation>
        </message>
    </context>
    <context>
        <name>_Fit</name>
        <message>
            <source>The coefficients</source>
            <translation>Коэффициенты</translation>
        </message>
        <message>
            <source>The exact coefficients fitted to the residual swing, with their standard errors.</source>
            <translation>Точные коэффициенты по остаточной девиации, с их средними квадратическими ошибками.</translation>
        </message>
        <message>
            <source>Compass heading (°)</source>
            <translation>Компасный курс (°)</translation>
        </message>
        <message>
            <source>Observed (°)</source>
            <translation>Наблюдённая (°)</translation>
        </message>
        <message>
            <source>Fitted (°)</source>
            <translation>Расчётная (°)</translation>
        </message>
        <message>
            <source>Residual (°)</source>
            <translation>Невязка (°)</translation>
        </message>
        <message>
            <source>Suspect</source>
            <translation>Сомнительно</translation>
        </message>
        <message>
            <source>Coefficient</source>
            <translation>Коэффициент</translation>
        </message>
        <message>
            <source>Exact (°)</source>
            <translation>Точный (°)</translation>
        </message>
        <message>
            <source>Standard error (°)</source>
            <translation>СКО (°)</translation>
        </message>
        <message>
            <source>As an old card prints it (°)</source>
            <translation>Как в старой таблице (°)</translation>
        </message>
        <message>
            <source>λ = {lam:.4f}{std}; constants of the simplified formula: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}</source>
            <translation>λ = {lam:.4f}{std}; постоянные упрощённой формулы: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}</translation>
        </message>
        <message>
            <source>⚠ The deflector was not read: the card carries over λ = {lam:.4f} from the card of {date}. If the spheres or the Flinders bar were moved, determine λ anew (Compass → λ from the deflector).</source>
            <translation>⚠ Отсчёты дефлектора не сняты: в таблицу переносится λ = {lam:.4f} из таблицы от {date}. Если шары или брусок Флиндерса перемещались, определите λ заново (Компас → λ по дефлектору).</translation>
        </message>
        <message>
            <source>⚠ No λ: the deflector was not read, so the card will have no λ. Single-heading updates need it: determine it now (Back to the shore page and read the deflector with each heading), or later with Compass → λ from the deflector.</source>
            <translation>⚠ Нет λ: отсчёты дефлектора не сняты, поэтому в таблице не будет λ. Он нужен для уточнения по одному курсу: определите его сейчас («Назад» на страницу берега и снимайте отсчёт дефлектора на каждом курсе) или позже: Компас → λ по дефлектору.</translation>
        </message>
        <message numerus="yes">
            <source>σ of one deviation {sigma:.2f}° (%n degree(s) of freedom)</source>
            <translation>
                <numerusform>σ одной девиации {sigma:.2f}° (%n степень свободы)</numerusform>
                <numerusform>σ одной девиации {sigma:.2f}° (%n степени свободы)</numerusform>
                <numerusform>σ одной девиации {sigma:.2f}° (%n степеней свободы)</numerusform>
            </translation>
        </message>
        <message>
            <source>No warnings: the swing is well spread and every reading fits.</source>
            <translation>Замечаний нет: курсы хорошо распределены, и все наблюдения согласуются.</translation>
        </message>
        <message>
            <source>suspect</source>
            <translation>сомнительно</translation>
        </message>
    </context>
    <context>
        <name>_Observation</name>
        <message>
            <source>The observation</source>
            <translation>Наблюдение</translation>
        </message>
        <message>
            <source>Steady on the heading; observe the deviation and read the deflector aboard.</source>
            <translation>Лягте на курс; определите девиацию и снимите отсчёт дефлектора на судне.</translation>
        </message>
        <message>
            <source>The update's observation is the one on the heading the ship is on now: observe it, correct what differs (the time too, or empty it for now), and Next records it.</source>
            <translation>Наблюдение для уточнения — на курсе, которым судно идёт сейчас: выполните его, исправьте то, что отличается (и время, или очистите его — тогда «сейчас»), и «Далее» его запишет.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Errors of the instruments&lt;/b&gt; (for the expected error of B and C):</source>
            <translation>&lt;b&gt;Ошибки приборов&lt;/b&gt; (для ожидаемой ошибки B и C):</translation>
        </message>
        <message>
            <source>Error of the deviation (°)</source>
            <translation>Ошибка девиации (°)</translation>
        </message>
        <message>
            <source>Error of the deflector aboard (%)</source>
            <translation>Ошибка дефлектора на судне (%)</translation>
        </message>
        <message>
            <source>Error of the deflector ashore (%)</source>
            <translation>Ошибка дефлектора на берегу (%)</translation>
        </message>
        <message>
            <source>Error of λ (%)</source>
            <translation>Ошибка λ (%)</translation>
        </message>
    </context>
    <context>
        <name>_Result</name>
        <message>
            <source>λ</source>
            <translation>Найденный λ</translation>
        </message>
        <message>
            <source>By the exact fit of the readings (with the deviations), and by the simplified formula: the mean of the readings aboard over the reading ashore.</source>
            <translation>По точному подбору по отсчётам (с учётом девиации) и по упрощённой формуле: средний отсчёт на судне, делённый на отсчёт на берегу.</translation>
        </message>
        <message>
            <source>Compass heading</source>
            <translation>Компасный курс</translation>
        </message>
        <message>
            <source>Deflector aboard / ashore</source>
            <translation>Дефлектор: судно / берег</translation>
        </message>
        <message>
            <source>&lt;b&gt;Known well enough&lt;/b&gt; for single-heading updates (better than {limit:.1f} %).</source>
            <translation>&lt;b&gt;Известен достаточно точно&lt;/b&gt; для уточнения по одному курсу (лучше {limit:.1f} %).</translation>
        </message>
        <message>
            <source>&lt;b&gt;Not known well enough&lt;/b&gt; for single-heading updates (needs {limit:.1f} %): read the deflector again, more carefully, or on more headings.</source>
            <translation>&lt;b&gt;Известен недостаточно точно&lt;/b&gt; для уточнения по одному курсу (нужно {limit:.1f} %): снимите отсчёты дефлектора снова, тщательнее или на большем числе курсов.</translation>
        </message>
        <message>
            <source>Deflector ashore: {shore:.2f}, spread {s:.2f}</source>
            <translation>Дефлектор на берегу: {shore:.2f}, разброс {s:.2f}</translation>
        </message>
        <message>
            <source>Deflector ashore: {shore:.2f}</source>
            <translation>Дефлектор на берегу: {shore:.2f}</translation>
        </message>
        <message>
            <source>λ exact = &lt;b&gt;{lam:.4f}&lt;/b&gt;{std}</source>
            <translation>λ точный = &lt;b&gt;{lam:.4f}&lt;/b&gt;{std}</translation>
        </message>
        <message>
            <source>λ by the simplified formula (mean aboard / ashore) = {mean:.4f} (differs by {diff:+.2f} %)</source>
            <translation>λ по упрощённой формуле (среднее на судне / берег) = {mean:.4f} (отличается на {diff:+.2f} %)</translation>
        </message>
        <message>
            <source>B and C found</source>
            <translation>Найденные B и C</translation>
        </message>
        <message>
            <source>Exact, with the simplified formula beside it for comparison.</source>
            <translation>Точно, а рядом для сравнения — по упрощённой формуле.</translation>
        </message>
        <message>
            <source>Solid: the card's deviation curve. Dashed: the curve with B and C as found now. The dot: the deviation observed.</source>
            <translation>Сплошная: кривая девиации по таблице. Пунктир: кривая с найденными сейчас B и C. Точка: наблюдённая девиация.</translation>
        </message>
        <message>
            <source>Coefficient</source>
            <translation>Коэффициент</translation>
        </message>
        <message>
            <source>Found now, exact (°)</source>
            <translation>Найден сейчас, точно (°)</translation>
        </message>
        <message>
            <source>Simplified formula (°)</source>
            <translation>Упрощённая формула (°)</translation>
        </message>
        <message>
            <source>Card (°)</source>
            <translation>Таблица (°)</translation>
        </message>
        <message>
            <source>Change = card − now (°)</source>
            <translation>Изменение = таблица − сейчас (°)</translation>
        </message>
        <message>
            <source>Expected error (°)</source>
            <translation>Ожидаемая ошибка (°)</translation>
        </message>
        <message>
            <source>Expected error of the deviation after the update: ± {M:.2f}°. Deflector aboard / (λ × ashore) = {ratio:.4f}.</source>
            <translation>Ожидаемая ошибка девиации после уточнения: ± {M:.2f}°. Дефлектор на судне / (λ × берег) = {ratio:.4f}.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Within tolerance:&lt;/b&gt; if nothing is moved the card is off by at most {change:.1f}° (tolerance {tol:g}°). No adjustment; unless a check observation contradicts it, the card's validity is extended.</source>
            <translation>&lt;b&gt;В пределах допуска:&lt;/b&gt; если ничего не перемещать, таблица расходится не более чем на {change:.1f}° (допуск {tol:g}°). Уничтожение девиации не требуется; если контрольное наблюдение этого не опровергнет, срок действия таблицы продлевается.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Beyond tolerance:&lt;/b&gt; the card is off by up to {change:.1f}° (tolerance {tol:g}°). Restore B and C with the correctors on the next page; the card's validity is extended only when a check observation confirms the restored card.</source>
            <translation>&lt;b&gt;Вне допуска:&lt;/b&gt; таблица расходится до {change:.1f}° (допуск {tol:g}°). Восстановите B и C уничтожителями на следующей странице; срок действия таблицы продлевается, только если контрольное наблюдение подтвердит восстановленную таблицу.</translation>
        </message>
        <message>
            <source> The change is within twice its own expected error: it may be measurement error — observe again (on another heading, or with better readings) before moving the correctors.</source>
            <translation> Изменение не превышает удвоенной собственной ожидаемой ошибки: это может быть ошибка измерения — повторите наблюдение (на другом курсе или с более точными отсчётами), прежде чем перемещать уничтожители.</translation>
        </message>
    </context>
    <context>
        <name>_Shore</name>
        <message>
            <source>The deflector ashore</source>
            <translation>Дефлектор на берегу</translation>
        </message>
        <message>
            <source>Read the same deflector ashore, away from any iron. Several readings are averaged.</source>
            <translation>Снимите отсчёт того же дефлектора на берегу, вдали от железа. Несколько отсчётов усредняются.</translation>
        </message>
        <message>
            <source>Shore &amp;readings:</source>
            <translation>&amp;Отсчёты на берегу:</translation>
        </message>
    </context>
    <context>
        <name>_Start</name>
        <message>
            <source>Full compensation</source>
            <translation>Полное уничтожение девиации</translation>
        </message>
        <message>
            <source>All five coefficients: reduce the deviation with the correctors by Airy's sequence, swing for the residual deviation, issue the card.</source>
            <translation>Все пять коэффициентов: уменьшить девиацию уничтожителями способом Эри, определить остаточную девиацию, выпустить таблицу.</translation>
        </message>
        <message>
            <source>full</source>
            <translation>полное уничтожение девиации</translation>
        </message>
        <message>
            <source>update</source>
            <translation>уточнение</translation>
        </message>
        <message>
            <source>lambda</source>
            <translation>λ</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>импорт</translation>
        </message>
        <message>
            <source>Previous card: {date} ({kind}).</source>
            <translation>Прежняя таблица: {date} ({kind}).</translation>
        </message>
        <message>
            <source>No previous card.</source>
            <translation>Прежней таблицы нет.</translation>
        </message>
        <message>
            <source>&amp;Adjuster:</source>
            <translation>&amp;Девиатор:</translation>
        </message>
        <message>
            <source>swinging ground, roads</source>
            <translation>девиационный полигон, рейд</translation>
        </message>
        <message>
            <source>λ from the deflector</source>
            <translation>λ по дефлектору</translation>
        </message>
        <message>
            <source>The shielding coefficient λ must be known to 0.8 % for single-heading updates.</source>
            <translation>Для уточнения по одному курсу коэффициент экранирования λ нужно знать с точностью 0,8 %.</translation>
        </message>
        <message>
            <source>not determined</source>
            <translation>не определён</translation>
        </message>
        <message>
            <source>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Card of {date}; λ now {lam}.</source>
            <translation>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Таблица от {date}; λ сейчас {lam}.</translation>
        </message>
        <message>
            <source>&amp;Observer:</source>
            <translation>&amp;Наблюдатель:</translation>
        </message>
        <message>
            <source>Single-heading update of B and C</source>
            <translation>Уточнение B и C по одному курсу</translation>
        </message>
        <message>
            <source>Restore the card's B and C on whatever heading the ship is on, typically on the leading line leaving port.</source>
            <translation>Восстановить табличные B и C на любом курсе, каким идёт судно, обычно на створе при выходе из порта.</translation>
        </message>
        <message>
            <source>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Card of {date}: A {A}, D {D}, E {E}, λ {lam:.4f}; the card's B {B}, C {C}.&lt;br&gt;Constants of the simplified formula: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</source>
            <translation>&lt;b&gt;{vessel}&lt;/b&gt; — {compass}&lt;br&gt;Таблица от {date}: A {A}, D {D}, E {E}, λ {lam:.4f}; табличные B {B}, C {C}.&lt;br&gt;Постоянные упрощённой формулы: M {M:+.2f}°, N {N:.4f}, U {U:+.2f}°, V {V:.4f}.</translation>
        </message>
        <message>
            <source>e.g. leading line 063°, Gdańsk outer port</source>
            <translation>напр. створ 063°, внешний порт Гданьска</translation>
        </message>
        <message>
            <source>&amp;Place:</source>
            <translation>&amp;Место:</translation>
        </message>
    </context>
    <context>
        <name>plots</name>
        <message>
            <source>Compass heading</source>
            <translation>Компасный курс</translation>
        </message>
        <message>
            <source>Deviation, easterly +</source>
            <translation>Девиация, E +</translation>
        </message>
        <message>
            <source>Coefficient</source>
            <translation>Коэффициент</translation>
        </message>
        <message>
            <source>B, C by the compass error book</source>
            <translation>B, C по журналу поправок компаса</translation>
        </message>
        <message numerus="yes">
            <source>card %n day(s) old</source>
            <translation>
                <numerusform>таблице %n день</numerusform>
                <numerusform>таблице %n дня</numerusform>
                <numerusform>таблице %n дней</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>settings</name>
        <message>
            <source>Step of the deviation table (degrees)</source>
            <translation>Шаг таблицы девиации (градусы)</translation>
        </message>
        <message>
            <source>Show angles as decimal degrees or degrees and minutes</source>
            <translation>Углы: в десятичных градусах или в градусах и минутах</translation>
        </message>
        <message>
            <source>A card older than this many days is marked old</source>
            <translation>Таблица девиации старше стольких дней помечается как старая</translation>
        </message>
        <message>
            <source>Mark a coefficient that moved more than this between cards (degrees)</source>
            <translation>Отмечать коэффициент, изменившийся между таблицами больше чем на (градусы)</translation>
        </message>
        <message>
            <source>Largest residual deviation of a compensated compass (degrees)</source>
            <translation>Наибольшая допустимая остаточная девиация (градусы)</translation>
        </message>
        <message>
            <source>A single-heading update within this needs no adjustment (degrees)</source>
            <translation>Уточнение по одному курсу в этих пределах не требует уничтожения девиации (градусы)</translation>
        </message>
        <message>
            <source>An update that leaves the compass out of tolerance: valid this many days (0: the card's own expiry)</source>
            <translation>Уточнение, после которого компас вне допуска: действует столько дней (0: срок таблицы девиации)</translation>
        </message>
        <message>
            <source>Observer's or adjuster's name, put on new cards</source>
            <translation>Имя наблюдателя или девиатора для новых таблиц девиации</translation>
        </message>
        <message>
            <source>Colours: day, dusk or night</source>
            <translation>Цвета: день, сумерки или ночь</translation>
        </message>
        <message>
            <source>Paper size for printing</source>
            <translation>Формат бумаги для печати</translation>
        </message>
        <message>
            <source>Language of the program and of what it prints (empty: the system's)</source>
            <translation>Язык программы и печати (пусто: язык системы)</translation>
        </message>
        <message>
            <source>How long a new card is valid (days)</source>
            <translation>Срок действия новой таблицы девиации (дни)</translation>
        </message>
        <message>
            <source>Heading feed: off, UDP or a serial port</source>
            <translation>Приём курса: выкл., UDP или последовательный порт</translation>
        </message>
        <message>
            <source>Heading feed: UDP port</source>
            <translation>Приём курса: порт UDP</translation>
        </message>
        <message>
            <source>Heading feed: address to listen on, or an IEC 61162-450 multicast group</source>
            <translation>Приём курса: адрес для приёма или группа многоадресной рассылки IEC 61162-450</translation>
        </message>
        <message>
            <source>Heading feed: serial port</source>
            <translation>Приём курса: последовательный порт</translation>
        </message>
        <message>
            <source>Heading feed: baud rate (4800 for NMEA 0183, 38400 for high speed)</source>
            <translation>Приём курса: скорость, бод (4800 для NMEA 0183, 38400 для высокой скорости)</translation>
        </message>
        <message>
            <source>Send the corrected heading (HDT from the magnetic compass)</source>
            <translation>Передавать исправленный курс (HDT от магнитного компаса)</translation>
        </message>
        <message>
            <source>Send the corrected heading to this address</source>
            <translation>Передавать исправленный курс на этот адрес</translation>
        </message>
        <message>
            <source>Send the corrected heading to this UDP port</source>
            <translation>Передавать исправленный курс на этот порт UDP</translation>
        </message>
    </context>
</TS>
